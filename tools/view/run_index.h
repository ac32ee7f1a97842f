#pragma once
// index.html of a report with many runs (skate regress; skate sweep may use it too): every run
// with a link to its replay (skate view), failed runs marked with their failing criteria, then
// a report's own text (Table I) and its figures.

#include <string>
#include <vector>

namespace skate::view {

struct IndexRun {
  std::string name;          // e.g. "wheels_straight trial 2"
  std::string conditions;    // the run's variation, "" nominal
  std::string replay;        // the replay's index.html, relative to the index ("" none)
  std::string replay_error;  // why there is no replay
  bool pass{false};
  std::string failed;  // the failing criteria, as the run's summary has them
};

struct RunIndex {
  std::string title;
  std::vector<IndexRun> runs;
  std::string text;                  // shown preformatted (Table I in Markdown)
  std::vector<std::string> figures;  // image paths relative to the index
};

// Writes the replay of the run in `report_dir` (into its view/ folder, from the page in
// `assets_dir`) and links it from an index in `index_dir`: sets entry->replay (relative), or
// entry->replay_error to why it could not be written.
void LinkReplay(const std::string& report_dir, const std::string& assets_dir,
                const std::string& index_dir, IndexRun* entry);

// Throws std::runtime_error naming the file when it cannot be written.
void WriteRunIndex(const std::string& path, const RunIndex& index);

}  // namespace skate::view
