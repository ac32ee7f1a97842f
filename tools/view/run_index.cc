#include "run_index.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "replay_writer.h"

namespace skate::view {
namespace {

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

void LinkReplay(const std::string& report_dir, const std::string& assets_dir,
                const std::string& index_dir, IndexRun* entry) {
  namespace fs = std::filesystem;
  try {
    ReplayOptions replay;
    replay.report_dir = report_dir;
    replay.assets_dir = assets_dir;
    entry->replay = fs::relative(WriteReplay(replay), fs::absolute(index_dir)).string();
  } catch (const std::exception& e) {
    entry->replay_error = e.what();
  }
}

void WriteRunIndex(const std::string& path, const RunIndex& index) {
  std::ofstream html(path, std::ios::trunc);
  int failed = 0;
  for (const IndexRun& r : index.runs) failed += r.pass ? 0 : 1;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
       << Escape(index.title) << "</title>\n<style>body{font:14px system-ui,sans-serif;margin:16px}"
       << "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;"
       << "text-align:left}tr.fail{background:#fde0e0}.fail b{color:#b71c1c}"
       << "img{max-width:100%;border:1px solid #ddd;margin:4px 0}</style></head><body>\n<h1>"
       << Escape(index.title) << "</h1>\n<p>" << index.runs.size() << " runs, " << failed
       << " failed.</p>\n<table><tr><th>run</th><th>variation</th><th>result</th><th>replay</th>"
       << "<th>failing criteria</th></tr>\n";
  for (const IndexRun& r : index.runs) {
    html << "<tr class=\"" << (r.pass ? "pass" : "fail") << "\"><td>" << Escape(r.name)
         << "</td><td>" << Escape(r.conditions.empty() ? "-" : r.conditions) << "</td><td>"
         << (r.pass ? "pass" : "<b>FAIL</b>") << "</td><td>";
    if (!r.replay.empty()) {
      html << "<a href=\"" << Escape(r.replay) << "\">replay</a>";
    } else {
      html << "no replay: " << Escape(r.replay_error);
    }
    html << "</td><td>" << Escape(r.failed) << "</td></tr>\n";
  }
  html << "</table>\n";
  if (!index.text.empty()) html << "<pre>" << Escape(index.text) << "</pre>\n";
  for (const std::string& figure : index.figures) {
    html << "<div><img src=\"" << Escape(figure) << "\" alt=\"" << Escape(figure) << "\"></div>\n";
  }
  html << "</body></html>\n";
  html.close();
  if (!html) throw std::runtime_error(path + ": cannot be written");
}

}  // namespace skate::view
