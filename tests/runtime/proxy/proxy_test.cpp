// Building a proxy: what its constructor rejects.
#include <stdexcept>

#include <gtest/gtest.h>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/proxy/proxy.hpp>

namespace rapteam::proxy {
namespace {

TEST(ProxyConstruction, ANullTeamContextIsRejectedBeforeItIsRead) {
  comm::SimulatedExecutor executor;
  comm::InProcessTransport transport(executor, 1);
  NullLogSink log;
  ProxyConfig config;
  config.id = "brigade-1";
  EXPECT_THROW(Proxy(std::move(config), ProxyServices{executor, transport, log}, nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace rapteam::proxy
