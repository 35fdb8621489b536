#include "dyncomic/document/timecode.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "dyncomic/common/error.h"
#include "dyncomic/common/str_cat.h"

namespace dyncomic {
namespace {

// NTSC rates run 1000/1001 of the nominal one (SMPTE ST 12-1).
constexpr double kNtscFactor = 1000.0 / 1001.0;

struct StandardRate {
  const char* name;
  TimecodeRate rate;
};

const std::array<StandardRate, 10>& standard_rates() {
  static const std::array<StandardRate, 10> rates = {{
      {"23.976", {24 * kNtscFactor, 24, false}},
      {"24", {24, 24, false}},
      {"25", {25, 25, false}},
      {"29.97", {30 * kNtscFactor, 30, true}},
      {"30", {30, 30, false}},
      {"48", {48, 48, false}},
      {"50", {50, 50, false}},
      {"59.94", {60 * kNtscFactor, 60, true}},
      {"60", {60, 60, false}},
      {"120", {120, 120, false}},
  }};
  return rates;
}

// A rate given as "29.97" matches 30000/1001 within this, frames per second.
constexpr double kRateTolerance = 0.005;
constexpr std::int64_t kSecondsPerDay = 24 * 3600;

// Labels skipped per minute at a drop-frame rate: 2 at 29.97, 4 at 59.94.
int dropped_per_minute(const TimecodeRate& rate) { return rate.drop_frame ? rate.nominal / 15 : 0; }

std::int64_t frames_per_day(const TimecodeRate& rate) {
  const std::int64_t labels = kSecondsPerDay * rate.nominal;
  // Every minute but each tenth drops its labels: 24 × 54 minutes a day.
  return labels - static_cast<std::int64_t>(dropped_per_minute(rate)) * 24 * 54;
}

}  // namespace

TimecodeRate timecode_rate(double fps, const std::string& field) {
  std::string names;
  for (const StandardRate& standard : standard_rates()) {
    if (std::abs(standard.rate.fps - fps) <= kRateTolerance) return standard.rate;
    names += names.empty() ? "" : ", ";
    names += standard.name;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%g", fps);
  throw RequestError(field, text, str_cat("expected a timecode rate: ", names));
}

TimecodeRate nearest_timecode_rate(double fps) {
  const TimecodeRate* best = &standard_rates()[0].rate;
  for (const StandardRate& standard : standard_rates())
    if (std::abs(standard.rate.fps - fps) < std::abs(best->fps - fps)) best = &standard.rate;
  return *best;
}

std::string timecode_text(std::int64_t frame, const TimecodeRate& rate) {
  const std::int64_t day = frames_per_day(rate);
  std::int64_t n = ((frame % day) + day) % day;
  const int drop = dropped_per_minute(rate);
  if (drop > 0) {
    // Labels skipped before frame n: `drop` in every minute but each tenth
    // (SMPTE ST 12-1 drop-frame counting).
    const std::int64_t per_ten_minutes = 600LL * rate.nominal - 9LL * drop;
    const std::int64_t per_minute = 60LL * rate.nominal - drop;
    const std::int64_t tens = n / per_ten_minutes, rest = n % per_ten_minutes;
    n += 9LL * drop * tens;
    if (rest > drop) n += drop * ((rest - drop) / per_minute);
  }
  const std::int64_t ff = n % rate.nominal;
  const std::int64_t seconds = n / rate.nominal;
  char text[64];
  std::snprintf(text, sizeof text, "%02lld:%02lld:%02lld%c%02lld",
                static_cast<long long>(seconds / 3600), static_cast<long long>(seconds / 60 % 60),
                static_cast<long long>(seconds % 60), drop > 0 ? ';' : ':',
                static_cast<long long>(ff));
  return text;
}

std::int64_t parse_timecode(std::string_view text, const TimecodeRate& rate,
                            const std::string& field) {
  const auto fail = [&](const std::string& why) -> std::int64_t {
    throw RequestError(field, std::string(text), why);
  };
  // HH:MM:SS:FF, the last separator ':' or ';' (or '.', as some tools write it).
  int parts[4] = {0, 0, 0, 0};
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (int k = 0; k < 4; ++k) {
    const auto [next, error] = std::from_chars(at, end, parts[k]);
    // Two digits a field; the frames three at rates above 99 fps.
    const long digits = next - at;
    if (error != std::errc() || !(digits == 2 || (k == 3 && digits == 3 && rate.nominal > 99)))
      return fail("expected a timecode HH:MM:SS:FF (01:00:00:00)");
    at = next;
    if (k < 3) {
      if (at == end || !(*at == ':' || (k == 2 && (*at == ';' || *at == '.'))))
        return fail("expected a timecode HH:MM:SS:FF (01:00:00:00)");
      ++at;
    }
  }
  if (at != end) return fail("expected a timecode HH:MM:SS:FF (01:00:00:00)");
  const int hh = parts[0], mm = parts[1], ss = parts[2], ff = parts[3];
  if (hh > 23 || mm > 59 || ss > 59) return fail("hours run to 23, minutes and seconds to 59");
  if (ff >= rate.nominal)
    return fail(str_cat("frames run to ", std::to_string(rate.nominal - 1), " at this rate"));
  const int drop = dropped_per_minute(rate);
  if (drop > 0 && ss == 0 && ff < drop && mm % 10 != 0)
    return fail("a drop-frame timecode skips this label (the first frames of a minute)");
  const std::int64_t minutes = 60LL * hh + mm;
  return (3600LL * hh + 60LL * mm + ss) * rate.nominal + ff - drop * (minutes - minutes / 10);
}

std::string timecode_at(double seconds, const TimecodeClock& clock) {
  // The frame showing that instant; a hair of slack so that exact frame
  // times (k / fps computed in floating point) land on frame k.
  constexpr double kSlack = 1e-6;
  const auto frame = static_cast<std::int64_t>(std::floor(seconds * clock.rate.fps + kSlack));
  return timecode_text(clock.start + frame, clock.rate);
}

}  // namespace dyncomic
