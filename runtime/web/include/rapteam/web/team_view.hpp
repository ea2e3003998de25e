// The live view of a team as one proxy knows it (issue 15, "a live view of the team"): its plan
// instances with their state, members and roles' holders, its role-allocation tasks, its
// counters and its blackboard, as the JSON the team page draws (interfaces/web-api.md, "team").
#pragma once

#include <cstddef>
#include <deque>
#include <string>

#include <rapteam/proxy/proxy.hpp>

namespace rapteam::web {

/// The last messages a team view shows: what the transport delivered, newest last.
struct MessageLog {
  std::size_t keep = 40;
  std::deque<std::string> lines;
  void add(std::string line) {
    lines.push_back(std::move(line));
    while (lines.size() > keep) {
      lines.pop_front();
    }
  }
};

/// {"type":"team","proxy":ID,"time":S,"plans":[...],"tasks":[...],"counters":{...},
///  "beliefs":[...],"messages":[...]}; `now_s` is the proxy's clock in seconds. At most
///  `max_beliefs` beliefs and only active plans plus the
/// last `max_ended` ended ones, so that a long run's page stays small. Call on the proxy's thread.
std::string team_view_json(const proxy::Proxy& proxy, double now_s,
                           const MessageLog* messages = nullptr, std::size_t max_beliefs = 200,
                           std::size_t max_ended = 20);

}  // namespace rapteam::web
