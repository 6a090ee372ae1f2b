#pragma once
/// @file
/// The messages between a process that starts agents (the supervisor, or a
/// host launcher) and its agent spawner (spawner.h): one SOCK_SEQPACKET
/// datagram each, over the socketpair the spawner inherited when it was
/// started. No name, no address: only the holder of the other end (the
/// process that started the spawner) can send requests.
///
///   request: "spawn <id>\n" then the agent's argv (argv[0] its program),
///            every argument ended by '\0'; exactly one descriptor attached
///            (SCM_RIGHTS), the agent's log, open for writing;
///   reply:   "started <id> <pid>\n" or "refused <id> <why>\n".
///
/// Decoding checks everything and says what was wrong.

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace atc::spawn {

inline constexpr std::size_t kMaxMessageBytes = 64 * 1024;
inline constexpr std::size_t kMaxReplyBytes = 4096;  // a refusal's text is cut to fit
inline constexpr std::size_t kMaxArgs = 512;

struct Request {
  std::uint64_t id = 0;
  std::vector<std::string> argv;  // the agent's command line, argv[0] first
};

struct Reply {
  std::uint64_t id = 0;
  pid_t pid = 0;        // of the agent, when started
  std::string refused;  // why not, "" when started
  bool ok() const { return refused.empty(); }
};

std::string encode(const Request& r);
std::string encode(const Reply& r);
/// "" or why `bytes` is not a request (`out` untouched then).
std::string decode_request(std::string_view bytes, Request& out);
/// "" or why `bytes` is not a reply (`out` untouched then).
std::string decode_reply(std::string_view bytes, Reply& out);

/// Sends one datagram, with `fd` attached if >= 0. "" or why not
/// ("the peer has closed the channel" when the other end is gone).
std::string send_message(int socket, std::string_view bytes, int fd = -1);

/// One received datagram and the descriptors that came with it (owned by
/// the caller, close-on-exec).
struct Received {
  bool closed = false;  // end of stream: the other end is gone
  std::string error;    // the datagram could not be read whole ("" if it was)
  std::string bytes;
  std::vector<int> fds;
};
/// Blocks for the next datagram of at most `max_bytes` (retries EINTR).
Received receive_message(int socket, std::size_t max_bytes = kMaxMessageBytes);

}  // namespace atc::spawn
