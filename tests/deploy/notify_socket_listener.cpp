// notify_socket_listener PATH — what systemd's end of $NOTIFY_SOCKET sees: binds a Unix datagram
// socket at PATH (mode 0666, so that a service user may send), prints every datagram received as one
// line (newlines inside it become spaces) and stops on SIGTERM/SIGINT. For systemd_units_test.sh.
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

namespace {
volatile sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: notify_socket_listener PATH\n");
    return 2;
  }
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (std::strlen(argv[1]) >= sizeof(address.sun_path)) {
    std::fprintf(stderr, "notify_socket_listener: path too long: %s\n", argv[1]);
    return 2;
  }
  std::strcpy(address.sun_path, argv[1]);
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ::unlink(argv[1]);
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    std::perror("notify_socket_listener: bind");
    return 1;
  }
  ::chmod(argv[1], 0666);
  struct sigaction action {};
  action.sa_handler = onSignal;  // no SA_RESTART: recv returns EINTR
  ::sigaction(SIGTERM, &action, nullptr);
  ::sigaction(SIGINT, &action, nullptr);
  std::printf("LISTENING\n");
  std::fflush(stdout);
  char buffer[4096];
  while (!g_stop) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n < 0) continue;
    std::string text(buffer, static_cast<std::size_t>(n));
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::printf("%s\n", text.c_str());
    std::fflush(stdout);
  }
  ::close(fd);
  ::unlink(argv[1]);
  return 0;
}
