// Loopback ports for the processes of a run (rapteam run --processes): chosen below the kernel's
// ephemeral range, so that no connection opened meanwhile can take one before its listener binds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rapteam::cli {

/// The lowest ephemeral port (/proc/sys/net/ipv4/ip_local_port_range; 32768 if unreadable). The
/// kernel hands ports from there up to every connection a process opens.
std::uint16_t lowest_ephemeral_port();

/// `n` distinct ports in [10000, lowest_ephemeral_port()) that 127.0.0.1 could bind (all bound at
/// once to check, then released for the processes to bind). Not the system's own choice (port
/// 0): that is an ephemeral port, which a connection another process opens meanwhile (a proxy to
/// its teammates, the simulator to a proxy) can take before the listener binds it. Which ports is
/// random and not part of a run's outcome. Throws std::runtime_error when too few are free.
std::vector<std::uint16_t> free_ports(std::size_t n);

}  // namespace rapteam::cli
