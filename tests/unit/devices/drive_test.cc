// Drive command and feedback: round trips through the database, E2E protection, errors.
#include "activedoor/devices/drive.h"

#include <gtest/gtest.h>

#include "activedoor/can/e2e_protector.h"
#include "door_db.h"

namespace activedoor::devices {
namespace {

using testing::DoorDb;

TEST(DriveCommand, RoundTripsTorqueEnableAndBrakeOnDrive1Command) {
  auto enc = DriveCommandEncoder::Create(DoorDb(), 1);
  auto dec = DriveCommandDecoder::Create(DoorDb(), 1);
  ASSERT_TRUE(enc) << enc.message();
  ASSERT_TRUE(dec) << dec.message();
  auto frame = enc->Encode({.enable = true, .brake_release = true, .torque = -12.34});
  ASSERT_TRUE(frame) << frame.message();
  EXPECT_EQ(frame->id, 256u);
  DriveCommand out;
  ASSERT_TRUE(dec->Decode(*frame, out));
  EXPECT_TRUE(out.enable);
  EXPECT_TRUE(out.brake_release);
  EXPECT_FALSE(out.fault_reset);
  EXPECT_NEAR(out.torque, -12.34, 0.005);
}

TEST(DriveCommand, FramesCarryValidCrcAndAnAdvancingCounter) {
  auto enc = DriveCommandEncoder::Create(DoorDb(), 2);
  ASSERT_TRUE(enc) << enc.message();
  EXPECT_EQ(enc->message().name, "Drive2_Command");
  auto a = enc->Encode({});
  auto b = enc->Encode({});
  ASSERT_TRUE(a && b);
  const std::uint16_t id = *enc->message().e2e_data_id;
  const can::E2eProfile p05 = can::E2eProfile::kP05;
  ASSERT_EQ(*can::E2eProfileOf(enc->message()), p05);
  EXPECT_EQ(can::E2eReadCrc(p05, std::span(a->data.data(), a->size)),
            can::E2eComputeCrc(p05, id, std::span(a->data.data(), a->size)));
  EXPECT_EQ(can::E2eReadCounter(p05, std::span(b->data.data(), b->size)),
            (can::E2eReadCounter(p05, std::span(a->data.data(), a->size)) + 1) % 256);
}

TEST(DriveCommand, TorqueOutsideTheDatabaseRangeIsAnErrorNamingTheSignal) {
  auto enc = DriveCommandEncoder::Create(DoorDb(), 1);
  ASSERT_TRUE(enc);
  auto frame = enc->Encode({.torque = 500.0});
  ASSERT_FALSE(frame);
  EXPECT_NE(frame.message().find("Drive1Cmd_TorqueSetpoint"), std::string::npos) << frame.message();
}

TEST(DriveCommand, JointOtherThanOneOrTwoIsAnError) {
  auto enc = DriveCommandEncoder::Create(DoorDb(), 3);
  ASSERT_FALSE(enc);
  EXPECT_NE(enc.message().find("1 or 2"), std::string::npos) << enc.message();
}

TEST(DriveCommand, DatabaseWithoutTheMessageIsAnErrorNamingIt) {
  can::Database empty;
  auto enc = DriveCommandEncoder::Create(empty, 1);
  ASSERT_FALSE(enc);
  EXPECT_NE(enc.message().find("Drive1_Command"), std::string::npos) << enc.message();
}

TEST(DriveFeedback, RoundTripsEverySignal) {
  auto enc = DriveFeedbackEncoder::Create(DoorDb(), 1);
  auto dec = DriveFeedbackDecoder::Create(DoorDb(), 1);
  ASSERT_TRUE(enc) << enc.message();
  ASSERT_TRUE(dec) << dec.message();
  DriveFeedback in{.enabled = true,
                   .brake_released = true,
                   .fault = true,
                   .ready = true,
                   .encoder_count = -123456,
                   .motor_current = 3.25,
                   .actuator_force = -150.5,
                   .motor_speed = 1500.0,
                   .temperature = 45.0,
                   .fault_code = 2};
  auto frame = enc->Encode(in);
  ASSERT_TRUE(frame) << frame.message();
  EXPECT_EQ(frame->id, 272u);
  DriveFeedback out;
  ASSERT_TRUE(dec->Decode(*frame, out));
  EXPECT_TRUE(out.enabled && out.brake_released && out.fault && out.ready);
  EXPECT_EQ(out.encoder_count, -123456);
  EXPECT_NEAR(out.motor_current, 3.25, 1e-3);
  EXPECT_NEAR(out.actuator_force, -150.5, 0.05);
  EXPECT_DOUBLE_EQ(out.motor_speed, 1500.0);
  EXPECT_DOUBLE_EQ(out.temperature, 45.0);
  EXPECT_EQ(out.fault_code, 2u);
}

TEST(DriveFeedback, FrameOfAnotherMessageIsAnError) {
  auto cmd = DriveCommandEncoder::Create(DoorDb(), 1);
  auto dec = DriveFeedbackDecoder::Create(DoorDb(), 1);
  ASSERT_TRUE(cmd && dec);
  auto frame = cmd->Encode({});
  ASSERT_TRUE(frame);
  DriveFeedback out;
  EXPECT_FALSE(dec->Decode(*frame, out));
}

}  // namespace
}  // namespace activedoor::devices
