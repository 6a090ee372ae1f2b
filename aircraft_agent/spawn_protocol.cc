#include "aircraft_agent/spawn_protocol.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace atc::spawn {
namespace {

/// Parses the decimal number at the start of `s` (digits only); advances `s`.
bool take_number(std::string_view& s, std::uint64_t& out) {
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, out);
  if (ec != std::errc() || p == s.data()) return false;
  s.remove_prefix(static_cast<std::size_t>(p - s.data()));
  return true;
}

bool take(std::string_view& s, std::string_view word) {
  if (s.substr(0, word.size()) != word) return false;
  s.remove_prefix(word.size());
  return true;
}

std::string printable(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  return out + (s.size() > 40 ? "..." : "");
}

}  // namespace

std::string encode(const Request& r) {
  std::string out = "spawn " + std::to_string(r.id) + "\n";
  for (const std::string& a : r.argv) {
    out += a;
    out += '\0';
  }
  return out;
}

std::string encode(const Reply& r) {
  if (r.ok()) return "started " + std::to_string(r.id) + " " + std::to_string(r.pid) + "\n";
  std::string why = r.refused.substr(0, kMaxReplyBytes - 64);  // the rest of the line fits in 64
  for (char& c : why) c = c == '\n' ? ' ' : c;  // one line
  return "refused " + std::to_string(r.id) + " " + why + "\n";
}

std::string decode_request(std::string_view bytes, Request& out) {
  if (bytes.size() > kMaxMessageBytes) return "request of " + std::to_string(bytes.size()) + " bytes, more than the limit";
  std::string_view s = bytes;
  Request r;
  if (!take(s, "spawn ")) return "not a spawn request (it begins \"" + printable(bytes) + "\")";
  if (!take_number(s, r.id) || !take(s, "\n")) return "spawn request without a decimal id and a newline";
  if (s.empty()) return "spawn request " + std::to_string(r.id) + " has no command line";
  if (s.back() != '\0') return "spawn request " + std::to_string(r.id) + ": its last argument is not ended by a NUL";
  while (!s.empty()) {
    const std::size_t end = s.find('\0');
    if (r.argv.size() == kMaxArgs) return "spawn request " + std::to_string(r.id) + ": more than " + std::to_string(kMaxArgs) + " arguments";
    r.argv.emplace_back(s.substr(0, end));
    s.remove_prefix(end + 1);
  }
  if (r.argv.front().empty()) return "spawn request " + std::to_string(r.id) + ": empty program name (argv[0])";
  out = std::move(r);
  return "";
}

std::string decode_reply(std::string_view bytes, Reply& out) {
  std::string_view s = bytes;
  Reply r;
  if (s.empty() || s.back() != '\n') return "reply not ended by a newline: \"" + printable(bytes) + "\"";
  s.remove_suffix(1);
  if (take(s, "started ")) {
    std::uint64_t pid = 0;
    if (!take_number(s, r.id) || !take(s, " ") || !take_number(s, pid) || !s.empty() || pid == 0 || pid > 0x7fffffff) {
      return "malformed started reply: \"" + printable(bytes) + "\"";
    }
    r.pid = static_cast<pid_t>(pid);
  } else if (take(s, "refused ")) {
    if (!take_number(s, r.id) || !take(s, " ") || s.empty()) return "malformed refused reply: \"" + printable(bytes) + "\"";
    r.refused = std::string(s);
  } else {
    return "unknown reply: \"" + printable(bytes) + "\"";
  }
  out = std::move(r);
  return "";
}

std::string send_message(int socket, std::string_view bytes, int fd) {
  struct iovec io {const_cast<char*>(bytes.data()), bytes.size()};
  struct msghdr m {};
  m.msg_iov = &io;
  m.msg_iovlen = 1;
  alignas(struct cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
  if (fd >= 0) {
    m.msg_control = control;
    m.msg_controllen = sizeof control;
    struct cmsghdr* c = CMSG_FIRSTHDR(&m);
    c->cmsg_level = SOL_SOCKET;
    c->cmsg_type = SCM_RIGHTS;
    c->cmsg_len = CMSG_LEN(sizeof(int));
    std::memcpy(CMSG_DATA(c), &fd, sizeof(int));
  }
  ssize_t n = -1;
  do {
    n = ::sendmsg(socket, &m, MSG_NOSIGNAL);
  } while (n < 0 && errno == EINTR);
  if (n == static_cast<ssize_t>(bytes.size())) return "";
  if (n < 0 && (errno == EPIPE || errno == ECONNRESET)) return "the peer has closed the channel";
  return std::string("sendmsg: ") + (n < 0 ? std::strerror(errno) : "short write");
}

Received receive_message(int socket, std::size_t max_bytes) {
  Received r;
  r.bytes.resize(max_bytes + 1);  // one more: a longer datagram shows as truncated
  struct iovec io {r.bytes.data(), r.bytes.size()};
  struct msghdr m {};
  m.msg_iov = &io;
  m.msg_iovlen = 1;
  alignas(struct cmsghdr) char control[CMSG_SPACE(4 * sizeof(int))] = {};
  m.msg_control = control;
  m.msg_controllen = sizeof control;
  ssize_t n = -1;
  do {
    n = ::recvmsg(socket, &m, MSG_CMSG_CLOEXEC);
  } while (n < 0 && errno == EINTR);
  if (n < 0) {
    r.closed = errno == ECONNRESET;
    r.error = std::string("recvmsg: ") + std::strerror(errno);
    r.bytes.clear();
    return r;
  }
  for (struct cmsghdr* c = CMSG_FIRSTHDR(&m); c != nullptr; c = CMSG_NXTHDR(&m, c)) {
    if (c->cmsg_level != SOL_SOCKET || c->cmsg_type != SCM_RIGHTS) continue;
    const std::size_t count = (c->cmsg_len - CMSG_LEN(0)) / sizeof(int);
    for (std::size_t i = 0; i < count; ++i) {
      int fd = -1;
      std::memcpy(&fd, CMSG_DATA(c) + i * sizeof(int), sizeof(int));
      r.fds.push_back(fd);
    }
  }
  // A zero-length datagram cannot be told from the end of the stream on
  // SOCK_SEQPACKET; no valid message is empty, so both end the channel.
  if (n == 0) {
    r.closed = true;
    r.bytes.clear();
    return r;
  }
  r.bytes.resize(static_cast<std::size_t>(n));
  if ((m.msg_flags & MSG_TRUNC) != 0) r.error = "datagram longer than " + std::to_string(max_bytes) + " bytes";
  if ((m.msg_flags & MSG_CTRUNC) != 0) r.error = "more than 4 descriptors attached";
  return r;
}

}  // namespace atc::spawn
