#pragma once
// Strict typed access to YAML fields, shared by the robot, scene and benchmark readers. Every
// error names the file and the key path (e.g. "scene.yaml: obstacles[2].radius") and the value.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <vector>

namespace crplan::yaml
{
    /// A node with the path that led to it, for error messages.
    struct Field
    {
        YAML::Node node;
        std::string file;  ///< where the document came from
        std::string key;   ///< key path inside it, e.g. "obstacles[2].radius"; empty at the root

        std::string path() const;  ///< "file.yaml: obstacles[2].radius"

        Field child(const std::string &key) const;
        Field item(std::size_t index) const;
        bool has(const std::string &key) const;

        [[noreturn]] void fail(const std::string &what) const;

        /// Throws unless the node is a mapping whose keys are all in `allowed`.
        void expectKeys(std::initializer_list<const char *> allowed) const;
        void expectMap() const;
        void expectSequence() const;
        std::size_t size() const;

        double toDouble() const;            ///< finite number
        double toDoubleOrInf() const;       ///< number, +inf allowed (e.g. `.inf`), never NaN
        double toPositive() const;          ///< finite and > 0
        double toNonNegative() const;       ///< finite and >= 0
        int toInt() const;
        bool toBool() const;
        std::string toString() const;
        Eigen::Vector3d toVector3() const;  ///< sequence of 3 finite numbers
        std::vector<Eigen::Vector3d> toVector3List() const;
        /// A file name, resolved against `directory` when relative; fails unless the file exists.
        /// Returns the absolute, normalised path.
        std::string toExistingFile(const std::string &directory) const;
    };

    /// Parses a file; throws InputError for unreadable files or YAML syntax errors.
    Field loadFile(const std::string &path);
    /// Parses `text`, which errors call `name` as they would a file; InputError on a syntax error.
    Field loadText(const std::string &text, const std::string &name);
}  // namespace crplan::yaml
