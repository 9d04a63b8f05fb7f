#pragma once
/// @file Files.hpp
/// The one place Whirl opens files it reads as input and writes files it produces.
///
/// Input (model, study, deck, time-history and table files): readInputFile() reads a regular
/// file of at most kMaxInputFileBytes whole, or throws one InputError naming the file, what it
/// was read as and why not (missing, a directory, a device such as /dev/zero, a FIFO, too
/// large, a read error with its errno text). Nothing is read from something that is not a
/// regular file, so no input can grow memory without bound or block the program.
///
/// Output (result tables, results.json, reports, figures' data and scripts, converted models
/// and decks, caches): writeFileAtomically() writes the whole text into a temporary file in the
/// folder of the destination, checks every write and the close, then renames it over the
/// destination; any failure removes the temporary file and throws one Error naming the file
/// and the reason (errno text, e.g. "No space left on device"). A destination that is a
/// symbolic link keeps the link: the file it points to is replaced. A destination that exists
/// and is not a regular file (a device such as /dev/null or /dev/full, a FIFO) is written
/// directly, with the same checks. The data is not fsync'ed: a failing write is always
/// reported, but a crash of the whole system just after a run may still lose files.
#include <cstdint>
#include <string>

#include "whirl/core/Export.hpp"

namespace whirl {

/// The largest input file Whirl reads: 64 MiB (a model or study is a few kB; a time history
/// of a million samples about 40 MB).
constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t(64) << 20;

/// The whole contents of the regular file `path`, read as `what` ("model file", "study file").
/// InputError "<path>: cannot open <what>: <reason>" if it cannot be opened, "<path>: cannot
/// read <what>: <reason>" if it is not a regular file, is larger than kMaxInputFileBytes or a
/// read fails.
WHIRL_API std::string readInputFile(const std::string& path, const std::string& what);

/// True if `path` names (through symbolic links) an existing regular file.
WHIRL_API bool isRegularFile(const std::string& path);

/// Writes `text` as the whole new contents of `path` (see the file comment). Error
/// "<path>: cannot write: <reason>" on any failure; the destination is then left as it was.
WHIRL_API void writeFileAtomically(const std::string& path, const std::string& text);

/// Creates the folder `dir` and its missing parents. Error "<dir>: cannot create the folder:
/// <reason>" if it cannot (e.g. a parent is a regular file) or `dir` exists and is not a folder.
WHIRL_API void createFolder(const std::string& dir);

}  // namespace whirl
