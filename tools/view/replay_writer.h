#pragma once
// skate view's logic: a run's report folder turned into a self-contained replay page, one folder
// that opens from file:// (index.html, the bundled app.js and app.css, and data.js: the run's
// scene and frames as one script, no fetch(), no modules). docs/view.md describes the page.

#include <string>

#include "skate/evaluation/json_file.h"

namespace skate::view {

struct ReplayOptions {
  std::string report_dir;  // a report folder of skate run (summary.json, provenance.json, logs)
  std::string out_dir;     // default <report_dir>/view
  std::string assets_dir;  // the built page: index.html, app.js, app.css (DefaultAssetsDir)
  double rate_hz{50.0};    // frames per second of robot time
};

// <exe_dir>/../share/skate/web: where the build tree and an install put the bundled page.
std::string DefaultAssetsDir(const std::string& exe_dir);

// Throws std::runtime_error naming the first asset of the built page missing from assets_dir.
void CheckPageAssets(const std::string& assets_dir);

// A page folder (the replay's, the live view's): the page's assets copied into `out_dir` and
// data.js setting window.SKATE_DATA to `data`, under a one-line `comment`. Returns the path of
// its index.html; throws std::runtime_error when a file cannot be written.
std::string WritePageFolder(const std::string& assets_dir, const std::string& out_dir,
                            const evaluation::Json& data, const std::string& comment);

// Writes the replay folder and returns the path of its index.html. Throws std::runtime_error
// (or ConfigError) naming the file that is missing or malformed.
std::string WriteReplay(const ReplayOptions& options);

}  // namespace skate::view
