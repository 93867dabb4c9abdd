// SIGINT and SIGTERM as a request to stop, and SIGUSR1 as one to report,
// for the commands that run until told (bridge, sensors): each finishes
// the frame or step it is in, then stops or reports. One handler per
// process, written once.
#pragma once

namespace kingpin::host {

// Installs the handlers (SIGUSR1's too when `report`); call once, before
// the loop that polls them.
void install_stop_signals(bool report = false);

// True once SIGINT or SIGTERM has arrived.
bool stop_requested();

// True once per SIGUSR1 that arrived since the last call.
bool take_report_request();

}  // namespace kingpin::host
