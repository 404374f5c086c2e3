#include "central_planner/node/planner_journal.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

#include "shared/common/errors.hpp"
#include "central_planner/node/durable_file.hpp"
#include "shared/dds/sample_codec.hpp"

namespace fleetmap::planner {
namespace {

using Bytes = std::vector<std::uint8_t>;
constexpr std::size_t kMagicBytes = 8;
constexpr std::size_t kHeaderBytes = kMagicBytes + 8;  // magic, generation
constexpr std::size_t kRecordHeaderBytes = 9;          // length, kind, checksum

template <typename T>
void Put(Bytes& out, T value) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &value, sizeof(T));  // little-endian hosts only (x86_64, arm64)
}

// Reads fixed-size values from a payload; every read past the end fails the whole payload.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <typename T>
  bool Get(T& value) {
    if (size_ - offset_ < sizeof(T)) return false;
    std::memcpy(&value, data_ + offset_, sizeof(T));
    offset_ += sizeof(T);
    return true;
  }
  const std::uint8_t* rest() const { return data_ + offset_; }
  std::size_t rest_size() const { return size_ - offset_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
};

std::uint32_t Checksum(std::uint8_t kind, const std::uint8_t* payload, std::size_t size) {
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, &kind, 1);
  crc = crc32(crc, payload, static_cast<uInt>(size));
  return static_cast<std::uint32_t>(crc);
}

Bytes Payload(const JournalEvent& e) {
  Bytes out;
  switch (e.kind) {
    case JournalKind::kRegion: {
      Put<std::uint64_t>(out, e.source);
      const Bytes cdr = dds::EncodeCdr(e.region);
      out.insert(out.end(), cdr.begin(), cdr.end());
      return out;
    }
    case JournalKind::kState:
      return dds::EncodeCdr(e.state);
    case JournalKind::kAssignment: {
      Put<std::uint8_t>(out, e.own_region ? 1 : 0);
      Put<double>(out, e.decision_ms);
      Put<std::uint64_t>(out, e.free_edges);
      Put<std::uint8_t>(out, e.has_attempt ? 1 : 0);
      Put<double>(out, e.midpoint.x());
      Put<double>(out, e.midpoint.y());
      Put<double>(out, e.attempt_length_m);
      const Bytes cdr = dds::EncodeCdr(e.assignment);
      out.insert(out.end(), cdr.begin(), cdr.end());
      return out;
    }
    case JournalKind::kRobotLost:
      Put<std::uint32_t>(out, e.robot_id);
      return out;
    case JournalKind::kUnobservable:
      Put<double>(out, e.midpoint.x());
      Put<double>(out, e.midpoint.y());
      return out;
    case JournalKind::kFinished:
      Put<std::uint8_t>(out, static_cast<std::uint8_t>(e.outcome));
      Put<std::uint32_t>(out, static_cast<std::uint32_t>(e.reason.size()));
      out.insert(out.end(), e.reason.begin(), e.reason.end());
      return out;
  }
  return out;
}

bool DecodeAssignment(Cursor& in, JournalEvent& e) {
  std::uint8_t own = 0, attempt = 0;
  double x = 0.0, y = 0.0;
  if (!in.Get(own) || !in.Get(e.decision_ms) || !in.Get(e.free_edges) || !in.Get(attempt) ||
      !in.Get(x) || !in.Get(y) || !in.Get(e.attempt_length_m))
    return false;
  e.own_region = own != 0;
  e.has_attempt = attempt != 0;
  e.midpoint = {x, y};
  const auto goal = dds::DecodeAssignmentCdr(in.rest(), in.rest_size());
  if (!goal || !goal->Ok()) return false;
  e.assignment = goal->value;
  return true;
}

// The event of one record's kind and payload; nullopt when the payload does not decode.
std::optional<JournalEvent> DecodePayload(std::uint8_t kind, const std::uint8_t* data,
                                          std::size_t size) {
  JournalEvent e;
  e.kind = static_cast<JournalKind>(kind);
  Cursor in(data, size);
  switch (e.kind) {
    case JournalKind::kRegion: {
      if (!in.Get(e.source)) return std::nullopt;
      const auto region = dds::DecodeRegionCdr(in.rest(), in.rest_size());
      if (!region || !region->Ok()) return std::nullopt;
      e.region = region->value;
      return e;
    }
    case JournalKind::kState: {
      const auto state = dds::DecodeStateCdr(data, size);
      if (!state || !state->Ok()) return std::nullopt;
      e.state = state->value;
      return e;
    }
    case JournalKind::kAssignment:
      if (!DecodeAssignment(in, e)) return std::nullopt;
      return e;
    case JournalKind::kRobotLost:
      if (!in.Get(e.robot_id) || in.rest_size() != 0) return std::nullopt;
      return e;
    case JournalKind::kUnobservable: {
      double x = 0.0, y = 0.0;
      if (!in.Get(x) || !in.Get(y) || in.rest_size() != 0) return std::nullopt;
      e.midpoint = {x, y};
      return e;
    }
    case JournalKind::kFinished: {
      std::uint8_t outcome = 0;
      std::uint32_t length = 0;
      if (!in.Get(outcome) || !in.Get(length) || outcome == 0 || outcome > 2 ||
          in.rest_size() != length)
        return std::nullopt;
      e.outcome = static_cast<exploration::Outcome>(outcome);
      e.reason.assign(reinterpret_cast<const char*>(in.rest()), length);
      return e;
    }
  }
  return std::nullopt;  // an unknown kind
}

// One record at `offset`: the event and the record's size, or the reason it is bad.
std::optional<JournalEvent> ReadRecord(const Bytes& file, std::size_t offset, std::size_t& size,
                                       std::string& problem) {
  const std::size_t left = file.size() - offset;
  if (left < kRecordHeaderBytes) {
    problem = "a record header cut short (" + std::to_string(left) + " bytes)";
    return std::nullopt;
  }
  std::uint32_t length = 0, crc = 0;
  std::memcpy(&length, file.data() + offset, 4);
  const std::uint8_t kind = file[offset + 4];
  std::memcpy(&crc, file.data() + offset + 5, 4);
  if (length > kMaxJournalRecordBytes) {
    problem = "a record length of " + std::to_string(length) + " bytes (corrupt)";
    return std::nullopt;
  }
  if (left - kRecordHeaderBytes < length) {
    problem = "a record cut short (" + std::to_string(left - kRecordHeaderBytes) + " of " +
              std::to_string(length) + " payload bytes)";
    return std::nullopt;
  }
  const std::uint8_t* payload = file.data() + offset + kRecordHeaderBytes;
  if (Checksum(kind, payload, length) != crc) {
    problem = "a record whose checksum does not match";
    return std::nullopt;
  }
  auto event = DecodePayload(kind, payload, length);
  if (!event) {
    problem = "a record of kind " + std::to_string(kind) + " whose content does not decode";
    return std::nullopt;
  }
  size = kRecordHeaderBytes + length;
  return event;
}

}  // namespace

Bytes EncodeRecord(const JournalEvent& event) {
  const Bytes payload = Payload(event);
  Bytes out;
  out.reserve(kRecordHeaderBytes + payload.size());
  const auto kind = static_cast<std::uint8_t>(event.kind);
  Put<std::uint32_t>(out, static_cast<std::uint32_t>(payload.size()));
  Put<std::uint8_t>(out, kind);
  Put<std::uint32_t>(out, Checksum(kind, payload.data(), payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

JournalContents ReadJournal(const std::string& path) {
  JournalContents out;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (access(path.c_str(), F_OK) != 0) return out;  // no journal yet
    throw InputError(path, "cannot read the planner journal: " + ErrnoText());
  }
  const Bytes file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return ParseJournal(file, path);
}

JournalContents ParseJournal(const std::vector<std::uint8_t>& file, const std::string& path) {
  JournalContents out;
  out.file_bytes = file.size();
  if (file.empty()) return out;
  const std::size_t magic = std::min(file.size(), kMagicBytes);
  if (std::memcmp(file.data(), kJournalMagic, magic) != 0)
    throw InputError(path, std::string("not a fleetmap planner journal of this version (no ") +
                               kJournalMagic + " header)");
  if (file.size() < kHeaderBytes) {
    out.problem = "the journal header cut short";  // died while creating it
    return out;
  }
  std::memcpy(&out.generation, file.data() + kMagicBytes, 8);
  std::size_t offset = kHeaderBytes;
  while (offset < file.size()) {
    std::size_t size = 0;
    auto event = ReadRecord(file, offset, size, out.problem);
    if (!event) {
      out.problem = "at byte " + std::to_string(offset) + ": " + out.problem + "; " +
                    std::to_string(file.size() - offset) + " bytes cut";
      break;
    }
    out.events.push_back(std::move(*event));
    offset += size;
  }
  out.valid_bytes = offset;
  return out;
}

JournalWriter::JournalWriter(const std::string& path, std::uint64_t valid_bytes,
                             std::uint64_t generation)
    : path_(path), generation_(generation) {
  Open(valid_bytes);
}

namespace {

Bytes Header(std::uint64_t generation) {
  Bytes out(kJournalMagic, kJournalMagic + kMagicBytes);
  Put<std::uint64_t>(out, generation);
  return out;
}

}  // namespace

void JournalWriter::Open(std::uint64_t valid_bytes) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path_, "cannot open the planner journal for writing: " + ErrnoText());
  if (::ftruncate(fd_, static_cast<off_t>(valid_bytes)) != 0 ||
      ::lseek(fd_, static_cast<off_t>(valid_bytes), SEEK_SET) < 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path_, "cannot cut the planner journal at byte " +
                                std::to_string(valid_bytes) + ": " + ErrnoText());
  }
  bytes_ = valid_bytes;
  if (valid_bytes == 0) {
    const Bytes header = Header(generation_);
    WriteAll(fd_, header.data(), header.size(), path_, "write the planner journal header");
    bytes_ = header.size();
  }
}

void JournalWriter::StartGeneration(std::uint64_t generation) {
  const Bytes header = Header(generation);
  ReplaceFile(path_, header.data(), header.size(),
              "planner journal of generation " + std::to_string(generation));
  ::close(fd_);
  fd_ = -1;
  generation_ = generation;
  records_ = 0;
  Open(header.size());
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::Append(const std::vector<JournalEvent>& events) {
  if (events.empty()) return;
  Bytes batch;
  for (const JournalEvent& e : events) {
    const Bytes record = EncodeRecord(e);
    batch.insert(batch.end(), record.begin(), record.end());
  }
  WriteAll(fd_, batch.data(), batch.size(), path_, "append to the planner journal");
  if (::fdatasync(fd_) != 0)
    throw InputError(path_, "cannot sync the planner journal to disk: " + ErrnoText());
  records_ += events.size();
  bytes_ += batch.size();
}

}  // namespace fleetmap::planner
