// The reader of tree-shaped data files (gaits and gait libraries, YAML or JSON by
// extension): both formats become one YAML::Node tree, read by TreeReader with exact number
// parsing (std::from_chars, so that a double written as its shortest text reads back the
// same) and errors that name the file and the key. Configuration files use
// yaml_reader.hpp and schema.hpp instead.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace hzdhlip::yaml {

enum class Format { Yaml, Json };

// The format of a file by its extension (.yaml/.yml or .json); InputError otherwise.
Format formatOf(const std::filesystem::path& file);
// Reads a YAML or JSON file into a node tree. JSON strings carry the tag "!" as quoted YAML
// scalars do, so that "0.5" (a string) is not taken for a number in either format.
YAML::Node parseYamlOrJson(const std::filesystem::path& file);

// The shortest decimal that reads back as the same double.
std::string numberText(double x);
// "prefix.key", or "key" for an empty prefix.
std::string joinKey(const std::string& prefix, const std::string& key);
// A node for a message: 'scalar', a sequence, a mapping, null, nothing.
std::string describe(const YAML::Node& n);

// Reads typed values from a node tree; every error names the file and the key.
class TreeReader {
 public:
  explicit TreeReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const;
  // `node` must be a mapping whose keys are all in required ∪ optional, without
  // duplicates, and that holds every required key.
  void checkKeys(const YAML::Node& node, const std::string& path, std::initializer_list<const char*> required,
                 std::initializer_list<const char*> optional) const;
  // A finite number. `where` locates an element inside the key ("row 3, column 5").
  double number(const YAML::Node& n, const std::string& key, const std::string& where = "") const;
  int integer(const YAML::Node& n, const std::string& key) const;
  std::string string(const YAML::Node& n, const std::string& key) const;
  std::vector<std::string> strings(const YAML::Node& n, const std::string& key) const;
  std::vector<double> numbers(const YAML::Node& n, const std::string& key) const;
  Eigen::VectorXd vector(const YAML::Node& n, const std::string& key) const;
  // A matrix as a sequence of rows; every row must have `cols` entries (`cols_what` says
  // what the columns are, for the message).
  Eigen::MatrixXd matrix(const YAML::Node& n, const std::string& key, Eigen::Index cols,
                         const std::string& cols_what) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace hzdhlip::yaml
