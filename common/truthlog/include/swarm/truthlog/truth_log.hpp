// Writer and reader of the ground-truth log directory.
//
//   swarm::truthlog::TruthLogWriter log("run/truth");   // creates the directory
//   log.write_state(state);  log.write_event(event);
//   auto all = swarm::truthlog::read_truth_log("run/truth");
#pragma once

#include <fstream>
#include <string>

#include "swarm/truthlog/records.hpp"

namespace swarm::truthlog {

class TruthLogWriter {
 public:
  // Creates `directory` (and parents) and both files with their headers;
  // throws TruthLogError when that fails.
  explicit TruthLogWriter(const std::string& directory);

  // Append one record; return false if the stream failed (disk full...).
  bool write_state(const StateRecord& record);
  bool write_event(const EventRecord& record);
  // Push buffered rows to disk (the destructor flushes too).
  bool flush();

 private:
  std::ofstream states_;
  std::ofstream events_;
  std::string line_;  // reused row buffer
};

// Reads a whole truth-log directory; throws TruthLogError naming file and line
// for a missing file, a wrong header or a malformed row.
TruthLog read_truth_log(const std::string& directory);

}  // namespace swarm::truthlog
