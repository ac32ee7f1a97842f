#include "replay_server.h"

#include <httplib.h>

#include <cstdio>

namespace skate::view {

int ServeFolder(const std::string& dir, int port) {
  httplib::Server server;
  if (!server.set_mount_point("/", dir)) {
    std::fprintf(stderr, "skate view: %s: not a folder to serve\n", dir.c_str());
    return 2;
  }
  if (!server.bind_to_port("127.0.0.1", port)) {
    std::fprintf(stderr, "skate view: cannot listen on 127.0.0.1:%d (in use?)\n", port);
    return 3;
  }
  std::printf("skate view: serving %s at http://127.0.0.1:%d/index.html (Ctrl-C stops)\n",
              dir.c_str(), port);
  std::fflush(stdout);
  return server.listen_after_bind() ? 0 : 3;
}

}  // namespace skate::view
