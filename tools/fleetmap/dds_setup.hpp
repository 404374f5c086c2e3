#pragma once
// How the `fleetmap` verbs that join the fleet's DDS domain (echo; later sim) find their
// domain id and Fast DDS profiles (docs/inspection.md). The fleet's documented default domain is
// kFleetDomainId; the profile file is the --profiles flag, else $FLEETMAP_DDS_PROFILES, else
// config/dds/fastdds_profiles.xml found above the executable (a build tree or the docker image
// keeps the repository around its binaries), else in the working directory. The participant
// profile is the flag, else $FLEETMAP_DDS_PARTICIPANT_PROFILE, else the loopback-only one.
// Nothing here depends on CLI11, so central_planner and robot_agent can reuse it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/dds/participant.hpp"
#include "shared/dds/topics.hpp"

namespace fleetmap::cli {

// The fleet's DDS domain when --domain is not given (shared/dds/topics.hpp, docs/inspection.md).
inline constexpr std::uint32_t kFleetDomainId = dds::kDefaultFleetDomain;
// Fast DDS' default port mapping (7400 + 250 * domain + offsets) fits below 65536 up to 232.
inline constexpr std::uint32_t kMaxDomainId = 232;
// Participants a fleet of one host may hold on one domain: 64 robots, the planner, the launcher's
// monitor and a few inspection tools (the port span a fresh domain must keep clear).
inline constexpr std::uint32_t kMaxFleetParticipants = 72;
inline constexpr const char* kProfilesEnv = "FLEETMAP_DDS_PROFILES";
inline constexpr const char* kParticipantProfileEnv = "FLEETMAP_DDS_PARTICIPANT_PROFILE";
inline constexpr const char* kSecurityEnv = "FLEETMAP_DDS_SECURITY";

// The XML profile file to load, by the rules above. Throws fleetmap::InputError when the flag or
// the variable names a missing file, fleetmap::ConfigError (listing where it looked) when no
// file is found.
std::string FindProfilesFile(const std::string& flag_value);

// The participant profile name, by the rules above.
std::string ParticipantProfileName(const std::string& flag_value);

// ParticipantOptions for `domain` with both look-ups applied. Throws ConfigError when the domain
// is above kMaxDomainId.
dds::ParticipantOptions FleetParticipantOptions(std::uint32_t domain,
                                                const std::string& profiles_flag,
                                                const std::string& participant_flag);

// The domains `fleetmap sim` and `fleetmap bench` choose from when no --domain is given: every
// port of theirs outside Linux's ephemeral range (dds/domain_ports.hpp, problem 6 of
// docs/benchmark.md), neither 0 nor kFleetDomainId. With the default range: 1..100 and 215..231.
// Throws ConfigError when the host's range leaves none.
std::vector<std::uint32_t> FreshDomainCandidates();

// The index of a random one of `candidates` that no process of this host uses now (its
// discovery port is free); of a random candidate when all are in use. `candidates` not empty.
std::size_t PickFreeDomain(const std::vector<std::uint32_t>& candidates);

// DDS-Security options (docs/security.md): the keystore is `keystore_flag`, else
// $FLEETMAP_DDS_SECURITY, else none (security off); `identity` is the program's identity in it.
// Throws InputError when the keystore named is not a directory or lacks the identity.
dds::SecurityOptions FleetSecurityOptions(const std::string& keystore_flag,
                                          const std::string& identity,
                                          const std::string& log_file);

}  // namespace fleetmap::cli
