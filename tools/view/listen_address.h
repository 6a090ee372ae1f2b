#pragma once
/// @file
/// Where the viewer listens, "[ADDR:]PORT": 8080, 127.0.0.1:8080,
/// 0.0.0.0:8080, [::1]:8080. Without an address it is 127.0.0.1: the
/// viewer is reachable from another host only when an address says so.

#include <boost/asio/ip/tcp.hpp>
#include <string>

namespace atc::view {

inline constexpr const char* kDefaultListenAddress = "127.0.0.1";

/// Parses `text`; throws std::invalid_argument saying what is wrong. Port 0
/// asks for any free port (the viewer prints the one it got).
boost::asio::ip::tcp::endpoint parse_listen_address(const std::string& text);

/// The page's address, for the line that tells the user ("http://127.0.0.1:8080/").
std::string page_url(const boost::asio::ip::tcp::endpoint& endpoint);

}  // namespace atc::view
