// Writing a command's output safely.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace dyncomic::cli {

// Writes `bytes` to `path`, or to standard output when `path` is "-".
//
// - A new path, or an existing regular file (also through a symbolic link),
//   is written to a temporary file beside it (beside the link's target) and
//   renamed into place only when complete and flushed to disk, so a failed
//   run never leaves a half-written file and never clobbers an existing one.
//   A replaced file keeps its permissions; a link stays a link.
// - Anything else that exists — a character device such as /dev/null or
//   /dev/stdout, a FIFO, a socket, or a link to one — is never replaced: it
//   is opened and written in place, as a shell's `>` would.
// - A folder is refused.
// Throws InputError naming `path` when the file cannot be written (no room on
// the device, no permission, a missing folder), with the system's reason.
void write_output(const std::string& path, std::string_view bytes);

// Makes SIGINT, SIGTERM and SIGHUP remove the temporary file write_output
// is filling (if any) before the process dies of the signal as it would
// have, so an interrupted command leaves no partial output and the file it
// would have replaced untouched. Signals that were ignored when the command
// started (nohup) stay ignored. Call once, before any output is written.
void remove_temporary_output_on_signals();

// Throws UsageError when `output` (not "-") names the same file as one of
// `inputs` (the same inode, whatever the spelling: a link, "./", a hard
// link): writing it would destroy what the command reads. Call it before
// reading anything, so the mistake costs no time. `option` names the option
// in the message ("-o"). Inputs that do not exist (yet) are ignored.
void check_output_path(const std::string& option, const std::string& output,
                       std::span<const std::string> inputs);

// Throws UsageError when two outputs of one command are one file (or both
// standard output): the second would overwrite the first.
void check_distinct_outputs(const std::string& option_a, const std::string& output_a,
                            const std::string& option_b, const std::string& output_b);

}  // namespace dyncomic::cli
