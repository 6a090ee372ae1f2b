#pragma once
/// @file
/// supervisor --view [ADDR:]PORT: the run's live view (atc_view, tools/view)
/// started as a child beside the run, on 127.0.0.1 unless an address is
/// given. It subscribes to the run's topics like any observer, so the run
/// neither waits for it nor depends on it; it is stopped when the run ends.

#include <memory>
#include <string>

#include "supervisor/process/child_process.h"
#include "supervisor/supervisor.h"

namespace atc {

/// Why `text` is not a --view value ("" if it is): [ADDR:]PORT, PORT 1..65535, ADDR an IP address.
std::string check_view_address(const std::string& text);

/// The page's URL for a --view value ("http://127.0.0.1:8080/").
std::string view_url(const std::string& text);

/// Starts atc_view for the run of `o` (o.view set), its output in
/// OUT/logs/view.log and its figures at exit in OUT/logs/view_stats.json.
/// Throws std::runtime_error if it cannot be started.
std::unique_ptr<ChildProcess> start_viewer(const SupervisorOptions& o);

}  // namespace atc
