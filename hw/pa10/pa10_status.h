// What the PA10 controller's status words say (facts from the public MhiPa10Arcnet driver's
// tables, descriptions in our words; hw/README.md). Each reply to a motion command carries one
// status word per servo and one for the communication CPU (the arm). In both, a few single bits
// are states or warnings and bits 4-11 (mask 0x0FF0) hold an alarm code, 0 when there is none.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace photomodel {

namespace servo_status {
constexpr uint16_t kPositiveAngleLimit = 0x0001;
constexpr uint16_t kNegativeAngleLimit = 0x0002;
constexpr uint16_t kUncontrollable = 0x4000;
constexpr uint16_t kPowerOff = 0x8000;
constexpr uint16_t kAlarmField = 0x0FF0;
}  // namespace servo_status

namespace servo_alarm {
constexpr uint16_t kPositionLimit = 0x0080;
constexpr uint16_t kOverVelocity = 0x00F0;
constexpr uint16_t kCommunicationTimeout = 0x0FF0;
}  // namespace servo_alarm

namespace arm_status {
constexpr uint16_t kDeadmanSwitchClosed = 0x0001;
constexpr uint16_t kPowerTemperatureWarning = 0x0002;
constexpr uint16_t kPower100VOn = 0x0004;
constexpr uint16_t kEmergencyStopOpen = 0x0008;
constexpr uint16_t kTeachingSwitchClosed = 0x1000;
constexpr uint16_t kLimitSwitchOpen = 0x2000;
constexpr uint16_t kUncontrollable = 0x4000;
constexpr uint16_t kAlarmField = 0x0FF0;
}  // namespace arm_status

namespace arm_alarm {
constexpr uint16_t kHostTimeout = 0x0050;  // communication with the upper controller (us)
}  // namespace arm_alarm

struct StatusEntry {
  uint16_t value;  // a bit (states) or a code in the alarm field (alarms)
  const char* description;
};

std::span<const StatusEntry> ServoStatusBits();
std::span<const StatusEntry> ServoAlarmCodes();
std::span<const StatusEntry> ArmStatusBits();
std::span<const StatusEntry> ArmAlarmCodes();

inline uint16_t AlarmCode(uint16_t status_word) { return status_word & 0x0FF0; }
// "0x0090 motor torque fault", or "0x0140 (not in the table)".
std::string DescribeServoAlarm(uint16_t code);
std::string DescribeArmAlarm(uint16_t code);
// Every set state bit's description, then the alarm (if any): for `arm status`.
std::vector<std::string> DescribeServoStatus(uint16_t status_word);
std::vector<std::string> DescribeArmStatus(uint16_t status_word);
// The whole tables, one "  0x0010  description" line each (`arm status --table`).
std::string StatusTablesText();

}  // namespace photomodel
