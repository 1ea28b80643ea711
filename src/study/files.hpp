#pragma once
// File helpers of the study module (private).
#include <filesystem>
#include <string>

namespace inpipe::study {

namespace fs = std::filesystem;

// The file's bytes ("" when it cannot be read).
std::string read_file(const fs::path& p);
// Writes beside and renames, so that an interrupted write never leaves half a file; sync: the
// bytes reach the disk before the rename (the store's files). InputError (the file, --out) when
// it cannot.
void write_file(const fs::path& p, const std::string& text, bool sync = false);
// Creates the directory and its parents; InputError (the directory, --out) when it cannot.
void make_directory(const fs::path& dir);

}  // namespace inpipe::study
