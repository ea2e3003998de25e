// A fire brigade in C++ over the RAP protocol (interfaces/rap-protocol.md), with the C++ client
// (interfaces/clients/cpp): it takes every FightFire role it is offered, reports progress in four
// steps, is done and observes the fire out. brigade.py is the fuller one (moving, water,
// reconnecting).
//
//   remote_rap_brigade HOST PORT RAP KEY_FILE
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <string>

#include <rapteam_rap/client.hpp>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s HOST PORT RAP KEY_FILE\n", argv[0]);
    return 2;
  }
  try {
    rapteam_rap::RapClient rap(argv[1], static_cast<std::uint16_t>(std::atoi(argv[2])), argv[3],
                               rapteam_rap::read_key(argv[4]));
    std::printf("connected (%s)\n", rap.welcome().value("resumed", false) ? "resumed" : "new");
    // Offers made before it connected come in the welcome; later ones as events.
    std::deque<nlohmann::json> pending;
    for (const auto& offer : rap.welcome().value("offers", nlohmann::json::array())) {
      pending.push_back({{"type", "offer"}, {"offer", offer["offer"]}, {"role", offer["role"]}});
    }
    while (true) {
      nlohmann::json event;
      if (!pending.empty()) {
        event = std::move(pending.front());
        pending.pop_front();
      } else {
        event = rap.next_event();
      }
      const std::string type = event.value("type", "");
      if (type == "offer") {
        const bool take = event["role"].value("capability", "") == "FightFire";
        rap.answer(event["offer"].get<std::uint64_t>(), take);
      } else if (type == "assigned" && event["role"].value("kind", "") == "domain") {
        const nlohmann::json role = {{"plan", event["role"]["plan"]},
                                     {"label", event["role"]["label"]}};
        for (int step = 1; step <= 4; ++step) {
          rap.progress(role, step / 4.0);
        }
        rap.done(role);
        // The fire is out: the observation that achieves the plan (its postcondition).
        const nlohmann::json binding = event["role"].value("binding", nlohmann::json::object());
        if (binding.contains("location")) {
          const std::string where = binding["location"].get<std::string>();
          rap.observe("Fire", where, {{"location", where}, {"extinguished", true}});
        }
        std::printf("%s done\n", role.dump().c_str());
      }
    }
  } catch (const rapteam_rap::ConnectionClosed&) {
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
