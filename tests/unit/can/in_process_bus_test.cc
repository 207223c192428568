#include "activedoor/can/in_process_bus.h"

#include <gtest/gtest.h>

namespace activedoor::can {
namespace {

Frame MakeFrame(std::uint32_t id, std::uint8_t first_byte, bool fd = false) {
  Frame frame;
  frame.id = id;
  frame.fd = fd;
  frame.size = fd ? 16 : 8;
  frame.data[0] = first_byte;
  return frame;
}

std::optional<ReceivedFrame> Take(CanBus& bus) {
  Expected<std::optional<ReceivedFrame>> received = bus.Receive();
  EXPECT_TRUE(received) << received.message();
  return received ? *received : std::nullopt;
}

TEST(InProcessBusTest, FrameReachesEveryOtherEndpointButNotItsSender) {
  InProcessBus bus;
  auto a = bus.Connect();
  auto b = bus.Connect();
  auto c = bus.Connect();
  ASSERT_TRUE(a->Send(MakeFrame(0x100, 7)));
  EXPECT_FALSE(Take(*a).has_value());
  for (InProcessEndpoint* other : {b.get(), c.get()}) {
    auto received = Take(*other);
    ASSERT_TRUE(received.has_value());
    EXPECT_EQ(received->frame.id, 0x100u);
    EXPECT_EQ(received->frame.data[0], 7);
  }
}

TEST(InProcessBusTest, EmptyQueueIsAnOutcomeNotAnError) {
  InProcessBus bus;
  auto a = bus.Connect();
  Expected<std::optional<ReceivedFrame>> received = a->Receive();
  ASSERT_TRUE(received);
  EXPECT_FALSE(received->has_value());
}

TEST(InProcessBusTest, FramesCarryTheInjectedBusTime) {
  InProcessBus bus;
  auto a = bus.Connect();
  auto b = bus.Connect();
  bus.set_now(42'000);
  ASSERT_TRUE(a->Send(MakeFrame(0x100, 1)));
  bus.set_now(43'000);
  ASSERT_TRUE(a->Send(MakeFrame(0x100, 2)));
  EXPECT_EQ(Take(*b)->kernel_stamp_ns, 42'000);
  EXPECT_EQ(Take(*b)->kernel_stamp_ns, 43'000);
}

TEST(InProcessBusTest, FiltersSelectWhatAnEndpointReceives) {
  InProcessBus bus;
  auto sender = bus.Connect();
  EndpointOptions options;
  options.filters = {IdFilter::Exact(0x110)};
  auto receiver = bus.Connect(options);
  ASSERT_TRUE(sender->Send(MakeFrame(0x100, 1)));
  ASSERT_TRUE(sender->Send(MakeFrame(0x110, 2)));
  auto received = Take(*receiver);
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(received->frame.id, 0x110u);
  EXPECT_FALSE(Take(*receiver).has_value());
}

TEST(InProcessBusTest, ClassicEndpointCannotSendFdAndDoesNotSeeIt) {
  InProcessBus bus;
  EndpointOptions classic;
  classic.fd_frames = false;
  auto old_node = bus.Connect(classic);
  auto fd_node = bus.Connect();
  Expected<SendOutcome> sent = old_node->Send(MakeFrame(0x100, 1, true));
  ASSERT_FALSE(sent);
  EXPECT_NE(sent.message().find("classic CAN only"), std::string::npos) << sent.message();
  ASSERT_TRUE(fd_node->Send(MakeFrame(0x100, 1, true)));
  EXPECT_FALSE(Take(*old_node).has_value());
}

TEST(InProcessBusTest, InvalidFrameIsRefusedWithTheReason) {
  InProcessBus bus;
  auto a = bus.Connect();
  Frame frame = MakeFrame(0x100, 1);
  frame.size = 9;
  Expected<SendOutcome> sent = a->Send(frame);
  ASSERT_FALSE(sent);
  EXPECT_NE(sent.message().find("9 bytes"), std::string::npos) << sent.message();
}

TEST(InProcessBusTest, TapCanDropAndAlterFramesOnTheWire) {
  InProcessBus bus;
  auto a = bus.Connect();
  auto b = bus.Connect();
  bus.set_tap([](Frame& frame) {
    if (frame.data[0] == 1) return false;  // lost
    frame.data[1] ^= 0x01;                 // corrupted
    return true;
  });
  ASSERT_TRUE(a->Send(MakeFrame(0x100, 1)));
  ASSERT_TRUE(a->Send(MakeFrame(0x100, 2)));
  auto received = Take(*b);
  ASSERT_TRUE(received.has_value());
  EXPECT_EQ(received->frame.data[0], 2);
  EXPECT_EQ(received->frame.data[1], 1);
  EXPECT_FALSE(Take(*b).has_value());
  EXPECT_EQ(bus.frames_on_wire(), 1u);
}

TEST(InProcessBusTest, FullQueueDropsNewFramesAndCountsThem) {
  InProcessBus bus;
  auto a = bus.Connect();
  EndpointOptions small;
  small.queue_capacity = 2;
  auto b = bus.Connect(small);
  for (std::uint8_t i = 0; i < 5; ++i) ASSERT_TRUE(a->Send(MakeFrame(0x100, i)));
  EXPECT_EQ(b->pending(), 2u);
  EXPECT_EQ(b->overflows(), 3u);
  EXPECT_EQ(Take(*b)->frame.data[0], 0);
}

TEST(InProcessBusTest, InjectedErrorsReachEndpointsThatSubscribe) {
  InProcessBus bus;
  auto subscribed = bus.Connect();
  EndpointOptions deaf;
  deaf.error_mask = 0;
  auto unsubscribed = bus.Connect(deaf);
  ErrorEvent bus_off;
  bus_off.classes = static_cast<std::uint32_t>(ErrorClass::kBusOff);
  bus.set_now(5);
  bus.InjectError(bus_off);
  auto received = Take(*subscribed);
  ASSERT_TRUE(received.has_value());
  ASSERT_TRUE(received->is_error());
  EXPECT_TRUE(received->error->bus_off());
  EXPECT_EQ(received->kernel_stamp_ns, 5);
  EXPECT_FALSE(Take(*unsubscribed).has_value());
}

TEST(InProcessBusTest, EndpointsOutliveTheBusObject) {
  std::unique_ptr<InProcessEndpoint> a, b;
  {
    InProcessBus bus;
    a = bus.Connect();
    b = bus.Connect();
  }
  ASSERT_TRUE(a->Send(MakeFrame(0x100, 3)));
  EXPECT_EQ(Take(*b)->frame.data[0], 3);
}

TEST(InProcessBusTest, DisconnectedEndpointNoLongerReceives) {
  InProcessBus bus;
  auto a = bus.Connect();
  auto b = bus.Connect();
  b.reset();
  auto c = bus.Connect();
  ASSERT_TRUE(a->Send(MakeFrame(0x100, 3)));
  EXPECT_EQ(c->pending(), 1u);
}

TEST(InProcessBusTest, SimulatedControllerGoesErrorPassiveBusOffAndRestarts) {
  InProcessBus bus;
  auto a = bus.Connect();
  auto b = bus.Connect();
  Frame frame;
  frame.id = 0x120;
  frame.size = 1;
  auto next_error = [](InProcessEndpoint& e) {
    auto r = e.Receive();
    EXPECT_TRUE(r);
    return r && *r && (*r)->is_error() ? std::optional<ErrorEvent>((*r)->error) : std::nullopt;
  };
  // Error-passive: an event with the counters, and frames still flow both ways.
  ASSERT_TRUE(bus.SetControllerState(1, ControllerState::kErrorPassive));
  auto passive = next_error(*b);
  ASSERT_TRUE(passive);
  EXPECT_TRUE(passive->error_passive());
  EXPECT_EQ(passive->tx_error_count, 128);
  ASSERT_TRUE(a->Send(frame));
  EXPECT_EQ(b->pending(), 1u);
  ASSERT_TRUE(b->Receive());
  // Bus-off: the event, sends fail, nothing is heard.
  ASSERT_TRUE(bus.SetControllerState(1, ControllerState::kBusOff));
  auto off = next_error(*b);
  ASSERT_TRUE(off);
  EXPECT_TRUE(off->bus_off());
  EXPECT_FALSE(b->Send(frame));
  ASSERT_TRUE(a->Send(frame));
  EXPECT_EQ(b->pending(), 0u);
  EXPECT_EQ(bus.controller_state(1), ControllerState::kBusOff);
  // Restart: back to error-active with a restarted event; the other endpoint was never touched.
  ASSERT_TRUE(b->RestartController());
  auto restarted = next_error(*b);
  ASSERT_TRUE(restarted);
  EXPECT_TRUE(restarted->restarted());
  EXPECT_EQ(bus.restarts(1), 1);
  EXPECT_EQ(bus.restarts(0), 0);
  EXPECT_TRUE(b->Send(frame));
  EXPECT_FALSE(bus.SetControllerState(2, ControllerState::kBusOff)) << "no third endpoint";
}

}  // namespace
}  // namespace activedoor::can
