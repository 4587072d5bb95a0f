#include "hw/pa10/pa10_status.h"

#include <array>
#include <cstdio>

namespace photomodel {
namespace {

// Values from the public driver's tables; the wording is ours.
constexpr std::array<StatusEntry, 4> kServoBits = {{
    {servo_status::kPositiveAngleLimit, "at the positive angle limit"},
    {servo_status::kNegativeAngleLimit, "at the negative angle limit"},
    {servo_status::kUncontrollable, "servo not controllable"},
    {servo_status::kPowerOff, "servo power off"},
}};

constexpr std::array<StatusEntry, 18> kServoAlarms = {{
    {0x0010, "shared memory fault"},
    {0x0020, "EEPROM fault"},
    {0x0050, "servo CPU fault"},
    {0x0060, "velocity deviation fault"},
    {0x0070, "resolver deviation fault"},
    {servo_alarm::kPositionLimit, "position limit exceeded"},
    {0x0090, "motor torque fault"},
    {0x00A0, "IPM (power module) fault"},
    {0x00B0, "brake short circuit"},
    {0x00C0, "motor-side resolver short circuit"},
    {0x00D0, "gear-side resolver short circuit"},
    {0x00E0, "over current"},
    {servo_alarm::kOverVelocity, "velocity limit exceeded"},
    {0x0100, "unidentified CPU fault"},
    {0x0110, "emergency stop switch closed"},
    {0x0120, "dead-man switch opened"},
    {0x0130, "limit switch closed"},
    {servo_alarm::kCommunicationTimeout, "communication timeout"},
}};

constexpr std::array<StatusEntry, 7> kArmBits = {{
    {arm_status::kDeadmanSwitchClosed, "dead-man switch closed"},
    {arm_status::kPowerTemperatureWarning, "power supply temperature warning"},
    {arm_status::kPower100VOn, "100 V power output on"},
    {arm_status::kEmergencyStopOpen, "emergency stop switch open"},
    {arm_status::kTeachingSwitchClosed, "teaching switch closed"},
    {arm_status::kLimitSwitchOpen, "limit switch open"},
    {arm_status::kUncontrollable, "arm not controllable"},
}};

constexpr std::array<StatusEntry, 10> kArmAlarms = {{
    {0x0020, "EEPROM fault"},
    {0x0030, "ARCNET initialisation error"},
    {0x0040, "communication CPU fault"},
    {arm_alarm::kHostTimeout, "communication with the host timed out"},
    {0x0060, "power supply temperature fault"},
    {0x0070, "100 V output fault"},
    {0x0100, "unidentified fault"},
    {0x0110, "emergency stop switch closed"},
    {0x0120, "dead-man switch opened"},
    {0x0130, "limit switch closed"},
}};

std::string Hex(uint16_t value) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%04X", value);
  return text;
}

std::string Describe(std::span<const StatusEntry> table, uint16_t code) {
  for (const StatusEntry& e : table) {
    if (e.value == code) return Hex(code) + " " + e.description;
  }
  return Hex(code) + " (not in the table)";
}

std::vector<std::string> DescribeWord(std::span<const StatusEntry> bits,
                                      std::span<const StatusEntry> alarms, uint16_t word,
                                      const char* alarm_kind) {
  std::vector<std::string> lines;
  for (const StatusEntry& e : bits) {
    if (word & e.value) lines.push_back(e.description);
  }
  if (const uint16_t code = AlarmCode(word); code != 0) {
    lines.push_back(std::string(alarm_kind) + " " + Describe(alarms, code));
  }
  return lines;
}

void AppendTable(std::string* text, const char* title, std::span<const StatusEntry> table) {
  *text += title;
  *text += "\n";
  for (const StatusEntry& e : table) *text += "  " + Hex(e.value) + "  " + e.description + "\n";
}

}  // namespace

std::span<const StatusEntry> ServoStatusBits() { return kServoBits; }
std::span<const StatusEntry> ServoAlarmCodes() { return kServoAlarms; }
std::span<const StatusEntry> ArmStatusBits() { return kArmBits; }
std::span<const StatusEntry> ArmAlarmCodes() { return kArmAlarms; }

std::string DescribeServoAlarm(uint16_t code) { return Describe(kServoAlarms, code); }
std::string DescribeArmAlarm(uint16_t code) { return Describe(kArmAlarms, code); }

std::vector<std::string> DescribeServoStatus(uint16_t word) {
  return DescribeWord(kServoBits, kServoAlarms, word, "alarm");
}
std::vector<std::string> DescribeArmStatus(uint16_t word) {
  return DescribeWord(kArmBits, kArmAlarms, word, "alarm");
}

std::string StatusTablesText() {
  std::string text;
  AppendTable(&text, "servo status bits (per axis)", kServoBits);
  AppendTable(&text, "servo alarm codes (per axis, bits 0x0FF0)", kServoAlarms);
  AppendTable(&text, "arm status bits (communication CPU)", kArmBits);
  AppendTable(&text, "arm alarm codes (communication CPU, bits 0x0FF0)", kArmAlarms);
  return text;
}

}  // namespace photomodel
