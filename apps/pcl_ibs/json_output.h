#pragma once
// How every command writes what it made: JSON (or text) to a file or stdout, with one error
// line when the file cannot be written (the overwrite check is checkWritableOutput, options.h,
// called before any work).
#include <nlohmann/json.hpp>

#include <string>

namespace pcl_ibs_cli {

/** Writes `text` to `path`; std::runtime_error "cannot write 'path'" if that fails. */
void writeTextFile(const std::string& text, const std::string& path);

/** Writes doc.dump(indent) and a newline to `path` (as writeTextFile). */
void writeJsonFile(const nlohmann::json& doc, const std::string& path, int indent = 1);

/** The same to stdout when `to_stdout` (a command's default output), else to `path`. */
void writeJsonOutput(const nlohmann::json& doc, const std::string& path, bool to_stdout,
                     int indent = 1);

} // namespace pcl_ibs_cli
