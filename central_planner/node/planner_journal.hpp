#pragma once
// The planner's journal on disk (issue 5, section 2): an append-only file of checksummed
// records, one per JournalEvent of the service (central_planner/service/journal_event.hpp).
// The node appends and syncs (fdatasync) the events of each loop before it publishes the map,
// status or assignment that follows from them, so whatever a robot was told survives a SIGKILL.
// On restart the records are read back in order and replayed into a fresh PlannerService.
//
// Layout (little-endian): the 8-byte magic "FMJRNL02" and a u64 generation, then records of
//   u32 payload length | u8 kind | u32 CRC-32 (zlib) of kind and payload | payload.
// Payloads: a region as u64 source then its topic's CDR bytes (shared/dds/sample_codec.hpp), a
// state as its CDR bytes; an assignment as u8 own_region, f64 decision_ms, u64 free_edges,
// u8 has_attempt, f64 x, f64 y, f64 edge length (the attempt's free edge, < 0 unknown), then
// its CDR bytes; a lost robot as u32 id; an unobservable edge as f64 x, f64 y; the outcome as
// u8 outcome (1 OK, 2 NOK), u32 length and the reason's bytes.
// A record cut short (the process died in the middle of write) or whose checksum or content is
// wrong ends the readable part: reading reports it, and opening for append truncates the file
// there, so the journal never holds a record after a bad one.
//
// Compaction (planner_snapshot.hpp): every so many records the node writes a snapshot of the
// whole service state that covers generation G, then replaces the journal by an empty one of
// generation G + 1 (written beside it and renamed over it). A restart loads the snapshot and
// replays only a journal of the next generation; one of generation G (the planner died between
// the two steps) is already in the snapshot.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "central_planner/service/journal_event.hpp"

namespace fleetmap::planner {

inline constexpr char kJournalMagic[9] = "FMJRNL02";  // 02: an attempt's edge length
// A record longer than this is taken as corrupt (a region at the validator's limits is far
// smaller, docs/input_limits.md).
inline constexpr std::uint32_t kMaxJournalRecordBytes = 16u << 20;

struct JournalContents {
  std::uint64_t generation = 0;
  std::vector<JournalEvent> events;
  std::uint64_t file_bytes = 0;
  std::uint64_t valid_bytes = 0;  // header and every good record; the rest is cut
  std::string problem;            // empty: the whole file was good
};

// Reads the journal at `path`; a missing or empty file has no events. Throws
// fleetmap::InputError naming the file when it cannot be read or does not start with the magic
// (not a journal: it is never cut).
JournalContents ReadJournal(const std::string& path);
// The same for the bytes of a journal file; `name` names it in errors (and the fuzz target).
JournalContents ParseJournal(const std::vector<std::uint8_t>& file, const std::string& name);

// The bytes of one record (exposed for the tests and the fuzz target).
std::vector<std::uint8_t> EncodeRecord(const JournalEvent& event);

class JournalWriter {
 public:
  // Opens `path` for appending at `valid_bytes` (ReadJournal's): a longer file is truncated
  // there first; when valid_bytes is 0 the file is started anew with the header of
  // `generation`. Throws fleetmap::InputError naming the file.
  JournalWriter(const std::string& path, std::uint64_t valid_bytes, std::uint64_t generation = 0);
  ~JournalWriter();
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;

  // Appends the records and syncs them to disk before returning. Throws fleetmap::InputError
  // naming the file when the disk refuses (the planner stops: a journal it cannot write would
  // lose the map on the next restart).
  void Append(const std::vector<JournalEvent>& events);
  // Replaces the journal by an empty one of `generation` (compaction after a snapshot).
  void StartGeneration(std::uint64_t generation);
  std::uint64_t generation() const { return generation_; }
  std::uint64_t records() const { return records_; }  // in this generation
  std::uint64_t bytes() const { return bytes_; }

 private:
  void Open(std::uint64_t valid_bytes);
  std::string path_;
  int fd_ = -1;
  std::uint64_t generation_ = 0;
  std::uint64_t records_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace fleetmap::planner
