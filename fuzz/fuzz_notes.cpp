// WebVTT and SubRip caption tracks → CueTrack (the notes stage), with the
// queries the comic makes of a track. The first byte picks the format.
#include <cstddef>
#include <cstdint>

#include "dyncomic/notes/cues.h"

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const dyncomic::CueFormat format =
      (data[0] & 1) != 0 ? dyncomic::CueFormat::kSubRip : dyncomic::CueFormat::kWebVtt;
  dyncomic::fuzz::expect_only_library_errors([&] {
    const dyncomic::CueTrack track =
        dyncomic::parse_cues(dyncomic::fuzz::as_text(data + 1, size - 1), format, "fuzz.vtt");
    (void)dyncomic::cue_boundaries(track);
    (void)dyncomic::cue_text_between(track, 0, 1e9);
  });
  return 0;
}
