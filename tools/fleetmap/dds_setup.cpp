#include "tools/fleetmap/dds_setup.hpp"

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include "shared/common/errors.hpp"
#include "shared/dds/domain_ports.hpp"
#include "shared/dds/topics.hpp"

namespace fleetmap::cli {
namespace {

namespace fs = std::filesystem;

std::string Env(const char* name) {
  const char* value = std::getenv(name);
  return value == nullptr ? std::string() : std::string(value);
}

// Candidate files: config/dds/fastdds_profiles.xml below each ancestor of the executable's
// directory (Linux /proc/self/exe), then below the working directory.
std::vector<fs::path> Candidates() {
  const fs::path relative{std::string(dds::kProfilesFileRelative)};
  std::vector<fs::path> out;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
      out.push_back(dir / relative);
      if (dir == dir.root_path()) break;
    }
  }
  out.push_back(fs::current_path(error) / relative);
  return out;
}

}  // namespace

std::string FindProfilesFile(const std::string& flag_value) {
  if (!flag_value.empty()) {
    if (!fs::is_regular_file(flag_value)) throw InputError(flag_value, "--profiles: no such file");
    return flag_value;
  }
  if (const auto from_env = Env(kProfilesEnv); !from_env.empty()) {
    if (!fs::is_regular_file(from_env)) {
      throw InputError(from_env, std::string("$") + kProfilesEnv + ": no such file");
    }
    return from_env;
  }
  std::string looked;
  for (const auto& candidate : Candidates()) {
    if (fs::is_regular_file(candidate)) return candidate.string();
    looked += (looked.empty() ? "" : ", ") + candidate.string();
  }
  throw ConfigError("Fast DDS profiles " + std::string(dds::kProfilesFileRelative) +
                    " not found (looked in " + looked + "); give --profiles FILE or set $" +
                    kProfilesEnv);
}

std::string ParticipantProfileName(const std::string& flag_value) {
  if (!flag_value.empty()) return flag_value;
  if (auto from_env = Env(kParticipantProfileEnv); !from_env.empty()) return from_env;
  return std::string(dds::kLoopbackParticipantProfile);
}

dds::ParticipantOptions FleetParticipantOptions(std::uint32_t domain,
                                                const std::string& profiles_flag,
                                                const std::string& participant_flag) {
  if (domain > kMaxDomainId) {
    throw ConfigError("--domain " + std::to_string(domain) + ": must be 0.." +
                      std::to_string(kMaxDomainId) + " (Fast DDS port mapping)");
  }
  dds::ParticipantOptions options;
  options.domain_id = domain;
  options.profiles_file = FindProfilesFile(profiles_flag);
  options.profile_name = ParticipantProfileName(participant_flag);
  return options;
}

std::vector<std::uint32_t> FreshDomainCandidates() {
  const auto ephemeral = dds::EphemeralPortRange();
  std::vector<std::uint32_t> domains = dds::DomainsOutsideEphemeralRange(
      kMaxDomainId, kMaxFleetParticipants, ephemeral, {kFleetDomainId});
  if (domains.empty()) {
    throw ConfigError("no DDS domain has its ports outside this host's ephemeral port range " +
                      std::to_string(ephemeral.first) + "-" + std::to_string(ephemeral.second) +
                      " (/proc/sys/net/ipv4/ip_local_port_range): give --domain");
  }
  return domains;
}

std::size_t PickFreeDomain(const std::vector<std::uint32_t>& candidates) {
  const std::size_t first = std::random_device{}() % candidates.size();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const std::size_t k = (first + i) % candidates.size();
    if (dds::UdpPortBindable(dds::DiscoveryPort(candidates[k]), false)) return k;
  }
  return first;
}

dds::SecurityOptions FleetSecurityOptions(const std::string& keystore_flag,
                                          const std::string& identity,
                                          const std::string& log_file) {
  dds::SecurityOptions security;
  const std::string from = keystore_flag.empty() ? std::string("$") + kSecurityEnv : "--security";
  security.keystore = keystore_flag.empty() ? Env(kSecurityEnv) : keystore_flag;
  if (security.keystore.empty()) return security;
  if (!fs::is_directory(security.keystore)) {
    throw InputError(security.keystore, from + ": no such keystore directory");
  }
  if (!fs::is_directory(fs::path(security.keystore) / identity)) {
    throw InputError(security.keystore, from + ": the keystore has no identity '" + identity +
                                            "' (scripts/make-keystore.sh --robots N)");
  }
  security.identity = identity;
  security.log_file = log_file;
  (void)dds::SecurityProperties(security);  // every file there, or the error names the missing one
  return security;
}

}  // namespace fleetmap::cli
