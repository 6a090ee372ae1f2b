#include "tools/view/listen_address.h"

#include <charconv>
#include <stdexcept>

namespace atc::view {

boost::asio::ip::tcp::endpoint parse_listen_address(const std::string& text) {
  std::string address = kDefaultListenAddress;
  std::string port = text;
  if (!text.empty() && text.front() == '[') {  // [IPv6]:PORT
    const auto close = text.find("]:");
    if (close == std::string::npos) throw std::invalid_argument("'" + text + "': expected [ADDR]:PORT for IPv6");
    address = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    address = text.substr(0, colon);
    port = text.substr(colon + 1);
  }
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value > 65535) {
    throw std::invalid_argument("'" + text + "': the port must be a whole number 0..65535, as [ADDR:]PORT");
  }
  boost::system::error_code bad;
  const boost::asio::ip::address ip = boost::asio::ip::make_address(address, bad);
  if (bad) throw std::invalid_argument("'" + text + "': '" + address + "' is not an IP address (use [ADDR:]PORT)");
  return {ip, static_cast<unsigned short>(value)};
}

std::string page_url(const boost::asio::ip::tcp::endpoint& e) {
  const std::string host = e.address().is_v6() ? "[" + e.address().to_string() + "]" : e.address().to_string();
  return "http://" + host + ":" + std::to_string(e.port()) + "/";
}

}  // namespace atc::view
