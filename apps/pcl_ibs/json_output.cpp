#include "json_output.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

namespace pcl_ibs_cli {

void writeTextFile(const std::string& text, const std::string& path) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out)
    throw std::runtime_error("cannot write '" + path + "'");
}

void writeJsonFile(const nlohmann::json& doc, const std::string& path, int indent) {
  writeTextFile(doc.dump(indent) + "\n", path);
}

void writeJsonOutput(const nlohmann::json& doc, const std::string& path, bool to_stdout,
                     int indent) {
  if (!to_stdout)
    return writeJsonFile(doc, path, indent);
  // Flushed, so what the command prints on stderr next comes after it.
  std::cout << doc.dump(indent) << "\n" << std::flush;
  if (!std::cout)
    throw std::runtime_error("cannot write the results to stdout");
}

} // namespace pcl_ibs_cli
