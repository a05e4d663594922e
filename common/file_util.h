#pragma once

// Small file helpers shared by everything that writes results.

#include <functional>
#include <ostream>
#include <string>

namespace wb {

// Lower-case hex SHA-256 of a file's bytes. Throws std::runtime_error if unreadable.
std::string Sha256OfFile(const std::string& path);
// Lower-case hex SHA-256 of a string's bytes.
std::string Sha256OfString(const std::string& bytes);

// A whole file's bytes. Throws std::runtime_error naming the path if unreadable.
std::string ReadFileToString(const std::string& path);

// Writes `contents` to `<path>.partial-<pid>`, then renames it onto `path`, so a
// reader never sees a half-written file. Throws std::runtime_error naming the path.
void WriteFileAtomically(const std::string& path, const std::string& contents);
// The same with the contents streamed by `write`, for files too large to hold
// as one string; if `write` throws, the partial file is removed and the
// exception passes on.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// SHA-256 of the running program (/proc/self/exe), computed once: cached
// results are reused only by the very build that made them.
const std::string& ProgramBuildId();

// Creates a folder and its missing parents. Throws std::runtime_error naming the
// path when that fails or when the path exists and is not a folder.
void MakeDirectories(const std::string& path);

}  // namespace wb
