#include "crplan/io/YamlFields.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"
#include "crplan/io/InputFile.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <unordered_map>

namespace crplan::yaml
{
    namespace
    {
        /// Flow-style text of a collection as the user wrote it, cut short.
        std::string flow(const YAML::Node &node)
        {
            YAML::Emitter out;
            out.SetSeqFormat(YAML::Flow);
            out.SetMapFormat(YAML::Flow);
            out << node;
            const std::string text = out.c_str();
            constexpr std::size_t longest = 80;
            return text.size() <= longest ? text : text.substr(0, longest - 3) + "...";
        }

        std::string describe(const YAML::Node &node)
        {
            if (!node.IsDefined())
                return "nothing: the key is missing";
            if (node.IsNull())
                return "nothing";
            if (node.IsScalar())
                return bounds::quoted(node.Scalar());
            return (node.IsSequence() ? "a sequence " : "a mapping ") + flow(node);
        }

        /// yaml-cpp answers a missing key with an invalid node that throws YAML::InvalidNode on
        /// any type query; a valid Undefined node instead lets the typed accessors report it.
        YAML::Node presentOrUndefined(const YAML::Node &node)
        {
            return node.IsDefined() ? node : YAML::Node(YAML::NodeType::Undefined);
        }
    }  // namespace

    std::string Field::path() const
    {
        return key.empty() ? file : file + ": " + key;
    }

    void Field::fail(const std::string &what) const
    {
        throw InputError(path() + ": " + what + " (got " + describe(node) + ")");
    }

    Field Field::child(const std::string &k) const
    {
        expectMap();
        return {presentOrUndefined(node[k]), file, key.empty() ? k : key + "." + k};
    }

    Field Field::item(std::size_t index) const
    {
        expectSequence();
        return {presentOrUndefined(node[index]), file, key + "[" + std::to_string(index) + "]"};
    }

    bool Field::has(const std::string &k) const
    {
        return node.IsMap() && node[k].IsDefined() && !node[k].IsNull();
    }

    void Field::expectMap() const
    {
        if (!node.IsMap())
            fail("expected a mapping");
    }

    void Field::expectSequence() const
    {
        if (!node.IsSequence())
            fail("expected a sequence");
    }

    std::size_t Field::size() const
    {
        expectSequence();
        return node.size();
    }

    void Field::expectKeys(std::initializer_list<const char *> allowed) const
    {
        expectMap();
        for (const auto &entry : node)
        {
            if (!entry.first.IsScalar())
                fail("keys must be plain names");
            const std::string name = entry.first.Scalar();
            bool known = false;
            for (const char *a : allowed)
                known = known || name == a;
            if (!known)
            {
                std::ostringstream list;
                for (const char *a : allowed)
                    list << (list.tellp() > 0 ? ", " : "") << a;
                throw InputError(path() + ": unknown key " + bounds::quoted(name) + " (allowed: " + list.str() + ")");
            }
        }
    }

    double Field::toDoubleOrInf() const
    {
        if (!node.IsScalar())
            fail("expected a number");
        double value = 0.0;
        if (!YAML::convert<double>::decode(node, value))
            fail("expected a number");
        if (std::isnan(value))
            fail("expected a number, not NaN");
        return value;
    }

    double Field::toDouble() const
    {
        const double value = toDoubleOrInf();
        if (!std::isfinite(value))
            fail("expected a finite number");
        return value;
    }

    double Field::toPositive() const
    {
        const double value = toDouble();
        if (value <= 0.0)
            fail("must be > 0");
        return value;
    }

    double Field::toNonNegative() const
    {
        const double value = toDouble();
        if (value < 0.0)
            fail("must be >= 0");
        return value;
    }

    int Field::toInt() const
    {
        int value = 0;
        if (!node.IsScalar() || !YAML::convert<int>::decode(node, value))
            fail("expected an integer");
        return value;
    }

    bool Field::toBool() const
    {
        bool value = false;
        if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
            fail("expected true or false");
        return value;
    }

    std::string Field::toString() const
    {
        if (!node.IsScalar())
            fail("expected a string");
        return node.Scalar();
    }

    Eigen::Vector3d Field::toVector3() const
    {
        if (!node.IsSequence() || node.size() != 3)
            fail("expected a sequence of 3 numbers");
        return {item(0).toDouble(), item(1).toDouble(), item(2).toDouble()};
    }

    std::vector<Eigen::Vector3d> Field::toVector3List() const
    {
        const std::size_t n = size();
        if (n == 0)
            fail("expected a non-empty sequence of [x, y, z] rows");
        std::vector<Eigen::Vector3d> out;
        out.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
            out.push_back(item(i).toVector3());
        return out;
    }

    std::string Field::toExistingFile(const std::string &directory) const
    {
        const std::filesystem::path given = toString();
        const std::filesystem::path path = given.is_absolute() ? given : std::filesystem::path(directory) / given;
        // A name the system cannot look up (too long, say) is as missing as a name not there.
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error))
            fail("no such file '" + path.string() + "'" + (error ? " (" + error.message() + ")" : ""));
        return std::filesystem::absolute(path).lexically_normal().string();
    }

    namespace
    {
        /// "line 1 and line 3"; with columns when both are on one line (a flow mapping).
        std::string placesOf(const YAML::Mark &a, const YAML::Mark &b)
        {
            const auto place = [&](const YAML::Mark &m)
            {
                return "line " + std::to_string(m.line + 1) +
                       (a.line == b.line ? ", column " + std::to_string(m.column + 1) : "");
            };
            return place(a) + " and " + place(b);
        }

        /// yaml-cpp keeps every entry of a mapping but looks keys up by the first, so a key given twice
        /// would silently lose its second value: every mapping of the document is checked here.
        void expectUniqueKeys(const YAML::Node &node, const std::string &file, const std::string &key)
        {
            const std::string where = key.empty() ? file : file + ": " + key;
            if (node.IsSequence())
            {
                for (std::size_t i = 0; i < node.size(); ++i)
                    expectUniqueKeys(node[i], file, key + "[" + std::to_string(i) + "]");
                return;
            }
            if (!node.IsMap())
                return;
            std::map<std::string, YAML::Node> seen;
            for (const auto &entry : node)
            {
                if (!entry.first.IsScalar())
                    continue;  // expectKeys rejects such keys where the reader looks at them
                const std::string name = entry.first.Scalar();
                const auto [first, inserted] = seen.emplace(name, entry.first);
                if (!inserted)
                    throw InputError(where + ": key " + bounds::quoted(name) + " given twice (" +
                                     placesOf(first->second.Mark(), entry.first.Mark()) + ")");
                expectUniqueKeys(entry.second, file, key.empty() ? name : key + "." + name);
            }
        }

        /// Counts the nodes of the first document as its readers see it, every alias standing for
        /// the whole node it names, from the parser's events: one pass over the text, however deep
        /// the aliases nest. InputError once the count passes `limit` ("billion laughs").
        class ExpandedSize : public YAML::EventHandler
        {
        public:
            ExpandedSize(std::size_t limit, std::string name)
                : limit_(limit)
                , name_(std::move(name))
            {
            }

            void OnDocumentStart(const YAML::Mark &) override {}
            void OnDocumentEnd() override {}
            void OnNull(const YAML::Mark &mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
            void OnScalar(const YAML::Mark &mark, const std::string &, YAML::anchor_t anchor,
                          const std::string &) override
            {
                leaf(mark, anchor);
            }
            void OnAlias(const YAML::Mark &mark, YAML::anchor_t anchor) override
            {
                // The parser knows every anchor it is given; one without a size is still open.
                const auto named = sizes_.find(anchor);
                if (named == sizes_.end())
                    throw InputError(name_ + ": line " + std::to_string(mark.line + 1) +
                                     ": an alias inside the node it names (the document would be infinite)");
                add(mark, named->second);
            }
            void OnSequenceStart(const YAML::Mark &mark, const std::string &, YAML::anchor_t anchor,
                                 YAML::EmitterStyle::value) override
            {
                open(mark, anchor);
            }
            void OnSequenceEnd() override { close(); }
            void OnMapStart(const YAML::Mark &mark, const std::string &, YAML::anchor_t anchor,
                            YAML::EmitterStyle::value) override
            {
                open(mark, anchor);
            }
            void OnMapEnd() override { close(); }

        private:
            void add(const YAML::Mark &mark, std::size_t nodes)
            {
                // total_ <= limit_ here, so the sum cannot overflow before the check.
                if (nodes > limit_ - total_)
                    throw InputError(name_ + ": line " + std::to_string(mark.line + 1) +
                                     ": the document's aliases expand it to more than " + std::to_string(limit_) +
                                     " YAML nodes (" + std::to_string(bounds::yamlNodesPerByte) +
                                     " per byte of its text); repeat fewer or smaller aliased nodes");
                total_ += nodes;
            }
            void leaf(const YAML::Mark &mark, YAML::anchor_t anchor)
            {
                add(mark, 1);
                if (anchor != YAML::NullAnchor)
                    sizes_[anchor] = 1;
            }
            void open(const YAML::Mark &mark, YAML::anchor_t anchor)
            {
                add(mark, 1);
                open_.push_back({anchor, total_ - 1});
            }
            void close()
            {
                const auto [anchor, start] = open_.back();
                open_.pop_back();
                if (anchor != YAML::NullAnchor)
                    sizes_[anchor] = total_ - start;
            }

            std::size_t limit_;
            std::string name_;
            std::size_t total_{0};
            std::vector<std::pair<YAML::anchor_t, std::size_t>> open_; ///< collections open: anchor, total at start
            std::unordered_map<YAML::anchor_t, std::size_t> sizes_;    ///< expanded size of each anchored node
        };

        /// `text` as a Field named `name`, YAML's exceptions as InputError naming it. Its expanded
        /// size is bounded first, so that neither the key check below nor a reader walks more
        /// nodes than the text has bytes times bounds::yamlNodesPerByte.
        Field parsed(const std::string &text, const std::string &name)
        {
            YAML::Node root;
            try
            {
                std::istringstream in(text);
                YAML::Parser parser(in);
                ExpandedSize size(bounds::yamlNodesPerByte * text.size() + 1024, name);
                parser.HandleNextDocument(size);
                root = YAML::Load(text);
            }
            catch (const YAML::Exception &e)
            {
                throw InputError(name + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                                 ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
            }
            expectUniqueKeys(root, name, "");
            return {root, name, ""};
        }
    } // namespace

    Field loadFile(const std::string &path)
    {
        return parsed(io::readInputFile(path, path), path);
    }

    Field loadText(const std::string &text, const std::string &name)
    {
        return parsed(text, name);
    }
}  // namespace crplan::yaml
