#pragma once
// skate view --serve: the replay folder over HTTP on localhost (cpp-httplib), for a browser that
// should not open file:// pages.

#include <string>

namespace skate::view {

// Serves `dir` at http://127.0.0.1:PORT/ until the process is stopped; returns non-zero when
// the port cannot be bound (the message on stderr names it).
int ServeFolder(const std::string& dir, int port);

}  // namespace skate::view
