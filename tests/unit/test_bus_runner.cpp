#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include "fake_plugins.hpp"
#include "test_support.hpp"
#include "wallslam/bus.hpp"
#include "wallslam/clock.hpp"
#include "wallslam/runner.hpp"

using namespace wallslam::core;
using wallslam::test::Recorder;
using wallslam::test::TempDir;

TEST(Bus, MemqDeliversInPublishOrderOnlyWhenDrained) {
  Bus bus("memq://");
  EXPECT_TRUE(bus.in_process());
  std::vector<int> got;
  bus.subscribe("A", [&](const uint8_t* d, std::size_t) { got.push_back(d[0]); });
  bus.subscribe("B", [&](const uint8_t* d, std::size_t) { got.push_back(100 + d[0]); });
  for (uint8_t i = 0; i < 5; ++i) {
    bus.publish(i % 2 ? "A" : "B", &i, 1);
  }
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(bus.drain(), 5u);
  EXPECT_EQ(got, (std::vector<int>{100, 1, 102, 3, 104}));
}

TEST(Bus, MessagesPublishedWhileDrainingAreDeliveredInTheSameDrain) {
  Bus bus("memq://");
  std::vector<std::string> got;
  bus.subscribe("A", [&](const uint8_t*, std::size_t) {
    got.push_back("A");
    uint8_t x = 0;
    bus.publish("B", &x, 1);
  });
  bus.subscribe("B", [&](const uint8_t*, std::size_t) { got.push_back("B"); });
  uint8_t x = 0;
  bus.publish("A", &x, 1);
  bus.publish("A", &x, 1);
  bus.drain();
  EXPECT_EQ(got, (std::vector<std::string>{"A", "A", "B", "B"}));
}

TEST(Bus, MemqHandsAMessageToItsSubscribersInTheOrderTheySubscribed) {
  Bus bus("memq://");
  std::vector<std::string> got;
  bus.subscribe("A", [&](const uint8_t*, std::size_t) {
    got.push_back("first");
    // Subscribed while A's message is delivered: hears the next one only.
    if (got.size() == 1) bus.subscribe("A", [&](const uint8_t*, std::size_t) { got.push_back("late"); });
  });
  bus.subscribe_all([&](const std::string& c, const uint8_t*, std::size_t) { got.push_back("all " + c); });
  bus.subscribe("A", [&](const uint8_t*, std::size_t) { got.push_back("third"); });
  bus.subscribe("A.B", [&](const uint8_t*, std::size_t) { got.push_back("A.B"); });  // a name, not a pattern
  uint8_t x = 0;
  bus.publish("A", &x, 1);
  bus.publish("AxB", &x, 1);
  bus.publish("A", &x, 1);
  EXPECT_EQ(bus.drain(), 3u);
  EXPECT_EQ(got, (std::vector<std::string>{"first", "all A", "third", "all AxB", "first", "all A", "third", "late"}));
  EXPECT_EQ(bus.messages_delivered(), 3u);
}

TEST(Bus, TypedRoundTripAndCountCheck) {
  Bus bus("memq://");
  msgs::laser_scan_t got{};
  bus.subscribe("SCAN", [&](const uint8_t* d, std::size_t n) { ASSERT_GE(got.decode(d, 0, int(n)), 0); });
  msgs::laser_scan_t m{};
  m.utime = 42;
  m.ranges = {1.f, 2.f, 3.f};
  m.nranges = 3;
  bus.publish_message("SCAN", m);
  bus.drain();
  EXPECT_EQ(got.utime, 42);
  EXPECT_EQ(got.ranges, m.ranges);
  m.nranges = 4;  // lies about its length
  EXPECT_THROW(bus.publish_message("SCAN", m), std::logic_error);
}

// Across processes a node may answer one message with hundreds (a repair's
// corrections); every one must reach the subscriber, not LCM's default 30.
TEST(Bus, ABurstOverTheNetworkTransportArrivesWhole) {
  const std::string url = "udpm://239.255.76.69:" + std::to_string(30000 + getpid() % 20000) + "?ttl=0";
  Bus sender(url), receiver(url);
  int got = 0;
  receiver.subscribe("BURST", [&](const uint8_t*, std::size_t) { ++got; });
  constexpr int kBurst = 120;  // four times LCM's default queue, far below a socket buffer
  for (int i = 0; i < kBurst; ++i) sender.publish("BURST", &i, sizeof i);
  // Ends when all have come or the transport has gone quiet for a while.
  while (got < kBurst && receiver.handle(2000)) {
  }
  EXPECT_EQ(got, kBurst);
}

TEST(Bus, BadTransportIsAnInputError) {
  EXPECT_THROW(Bus("carrier-pigeon://"), InputError);
}

namespace {

PipelinePlan fake_plan(const std::filesystem::path& out, const std::vector<Override>& overrides = {}) {
  static Registry registry = wallslam::test::fake_registry();
  wallslam::test::write_file(out / "p.yaml", R"(nodes:
  - { name: source, plugin: counting_source, params: { count: 3 }, publishes: { scan: SCAN } }
  - { name: relay, plugin: relay, subscribes: { scan: SCAN }, publishes: { pose: POSE } }
  - { name: sink, plugin: recorder, subscribes: { pose: POSE, scan: SCAN } }
)");
  return validate_pipeline(load_pipeline(out / "p.yaml", Variables(), overrides), registry);
}

}  // namespace

TEST(Runner, MemqRunHandlesEveryCascadeBeforeTheNextSourceStep) {
  TempDir dir("runner_order");
  Recorder::log().clear();
  RunOptions options;
  options.output_dir = dir.path();
  const RunReport report = run_pipeline(fake_plan(dir.path()), options);
  EXPECT_EQ(report.source_steps, 3u);
  // The sink subscribed to SCAN after the relay did, but a scan's poses are
  // queued behind it, so each scan shows up before its own poses.
  EXPECT_EQ(Recorder::log(),
            (std::vector<std::string>{"scan 0", "pose 0.0", "pose 0.1", "scan 1", "pose 1.0", "pose 1.1",
                                      "scan 2", "pose 2.0", "pose 2.1", "finish"}));
  EXPECT_TRUE(std::filesystem::exists(dir / "metrics.json"));
  EXPECT_DOUBLE_EQ(utime_to_seconds(report.last_utime - report.first_utime), 0.2);
}

TEST(Runner, ASinkOnAThreadOfItsOwnFinishesThereAfterEveryMessageItsInputsSent) {
  TempDir dir("runner_finish_beside");
  Recorder::log().clear();
  RunOptions options;
  options.output_dir = dir.path();
  // The sink's inputs are the source's and the relay's: once the relay has
  // finished, the sink's finish goes to the sink's own thread, behind the
  // messages it has been handed.
  run_pipeline(fake_plan(dir.path(), {Override::parse("sink.thread=true")}), options);
  EXPECT_NE(Recorder::finish_thread(), std::this_thread::get_id());
  EXPECT_EQ(Recorder::log(),
            (std::vector<std::string>{"scan 0", "pose 0.0", "pose 0.1", "scan 1", "pose 1.0", "pose 1.1",
                                      "scan 2", "pose 2.0", "pose 2.1", "finish"}));
  // Inline, the same, on this thread.
  Recorder::log().clear();
  options.output_dir = dir / "inline";
  run_pipeline(fake_plan(dir.path()), options);
  EXPECT_EQ(Recorder::finish_thread(), std::this_thread::get_id());
  EXPECT_EQ(Recorder::log().size(), 10u);
}

TEST(Runner, SameInputSameLogAndMetricsWithoutTiming) {
  TempDir dir("runner_determinism");
  RunOptions options;
  options.timing_in_metrics = false;
  std::vector<std::string> logs[2];
  std::string metrics[2];
  for (int i = 0; i < 2; ++i) {
    Recorder::log().clear();
    options.output_dir = dir / ("run" + std::to_string(i));
    run_pipeline(fake_plan(dir.path()), options);
    logs[i] = Recorder::log();
    metrics[i] = wallslam::test::read_file(options.output_dir / "metrics.json");
  }
  EXPECT_EQ(logs[0], logs[1]);
  EXPECT_EQ(metrics[0], metrics[1]);
  EXPECT_EQ(metrics[0].find("timing"), std::string::npos);
}

TEST(Runner, OnlyNeedsANetworkTransport) {
  TempDir dir("runner_only");
  RunOptions options;
  options.output_dir = dir.path();
  options.only = {"sink"};
  EXPECT_THROW(run_pipeline(fake_plan(dir.path()), options), InputError);
}

TEST(Bus, MessagesThatFeedThemselvesEndTheDrainWithAnError) {
  Bus bus("memq://", "p.yaml: transport");
  bus.subscribe("ECHO", [&](const uint8_t* d, std::size_t n) { bus.publish("ECHO", d, n); });
  uint8_t x = 0;
  bus.publish("ECHO", &x, 1);
  try {
    bus.drain();
    FAIL() << "the loop was not stopped";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("channel 'ECHO'"), std::string::npos) << e.what();
  }
}

// The first interrupt asks the run to stop after its step; a second one,
// while that is pending, ends the process there and then (exit 128 + signal).
TEST(Runner, ASecondInterruptEndsTheProcessAtOnce) {
  const pid_t pid = fork();
  if (pid == 0) {
    interrupt_flag() = false;
    install_interrupt_handlers();
    raise(SIGINT);
    if (!interrupt_flag()) _exit(3);  // the first one must only ask
    raise(SIGINT);
    _exit(4);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
}
