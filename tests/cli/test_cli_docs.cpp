// The README and docs/README.md against what they describe (issue #25 point 6): every command line of
// the README's usage block names a subcommand and only options that subcommand has, every subcommand
// is in the block, and every page of docs/ is listed in docs/README.md.
#include "CliRunner.hpp"
#include "Files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using crplan::test::readFile;
using crplan::test::runCrplan;

namespace
{
    const std::string sourceDir = CRPLAN_SOURCE_DIR;

    /// The lines of the README's "## Command line" usage block, continuation lines (ending in '\')
    /// joined to the line they continue.
    std::vector<std::string> usageLines()
    {
        const std::string readme = readFile(sourceDir + "/README.md");
        const std::size_t section = readme.find("\n## Command line\n");
        const std::size_t begin = readme.find("```sh\n", section);
        const std::size_t end = readme.find("\n```", begin);
        if (section == std::string::npos || begin == std::string::npos || end == std::string::npos)
            return {};
        std::istringstream block(readme.substr(begin + 6, end - begin - 6));
        std::vector<std::string> lines;
        bool continued = false;
        for (std::string line; std::getline(block, line);)
        {
            const bool continues = !line.empty() && line.back() == '\\';
            if (continues)
                line.pop_back();
            if (continued)
                lines.back() += " " + line;
            else
                lines.push_back(line);
            continued = continues;
        }
        return lines;
    }

    std::vector<std::string> words(const std::string &line)
    {
        std::istringstream in(line);
        std::vector<std::string> out;
        for (std::string word; in >> word;)
            out.push_back(word);
        return out;
    }

    /// `crplan <command…> --help`.
    std::string helpOf(std::vector<std::string> command)
    {
        command.push_back("--help");
        const auto r = runCrplan(command);
        EXPECT_EQ(r.exitCode, 0) << r.describe();
        return r.out;
    }

    /// The names listed under "Subcommands:" in a help text.
    std::set<std::string> subcommandsIn(const std::string &help)
    {
        std::set<std::string> names;
        const std::size_t start = help.find("\nSubcommands:\n");
        if (start == std::string::npos)
            return names;
        std::istringstream lines(help.substr(start + 14));
        for (std::string line; std::getline(lines, line) && line.rfind("  ", 0) == 0;)
            names.insert(words(line).front());
        return names;
    }

    /// Whether the help text lists `option` (e.g. "--out" in "  -o,--out TEXT REQUIRED").
    bool listsOption(const std::string &help, const std::string &option)
    {
        const std::regex listed("(^|[ ,])" + option + "([ ,={]|$)"); // "--no-x{false}": CLI11's negated flag
        std::istringstream lines(help);
        for (std::string line; std::getline(lines, line);)
            if (line.rfind("  -", 0) == 0 && std::regex_search(words(line).front(), listed))
                return true;
        return false;
    }
} // namespace

TEST(ReadmeUsage, EveryCommandLineNamesASubcommandAndOptionsItHas)
{
    const std::vector<std::string> lines = usageLines();
    ASSERT_GE(lines.size(), 10u) << "no usage block under '## Command line' in README.md";
    const std::set<std::string> subcommands = subcommandsIn(helpOf({}));
    const std::regex option("(^|[\\s\\[|(])(--?[a-z][a-z0-9-]*)");
    for (const std::string &line : lines)
    {
        const std::vector<std::string> w = words(line);
        ASSERT_GE(w.size(), 2u) << line;
        EXPECT_EQ(w[0], "crplan") << line;
        // The subcommand (and a nested one, e.g. `problems generate`), or none for `crplan --version`.
        std::vector<std::string> command;
        if (w[1].front() != '-')
        {
            EXPECT_EQ(subcommands.count(w[1]), 1u) << "README usage names no subcommand '" << w[1] << "': " << line;
            command.push_back(w[1]);
            if (w.size() > 2 && subcommandsIn(helpOf(command)).count(w[2]) == 1)
                command.push_back(w[2]);
        }
        const std::string help = helpOf(command);
        for (auto it = std::sregex_iterator(line.begin(), line.end(), option); it != std::sregex_iterator(); ++it)
        {
            const std::string name = (*it)[2];
            EXPECT_TRUE(listsOption(help, name)) << "crplan " << (command.empty() ? "" : command.front())
                                                 << " has no option " << name << ": " << line;
        }
    }
}

TEST(ReadmeUsage, EverySubcommandIsInTheUsageBlock)
{
    std::set<std::string> documented;
    for (const std::string &line : usageLines())
        if (const auto w = words(line); w.size() > 1)
            documented.insert(w[1]);
    for (const std::string &subcommand : subcommandsIn(helpOf({})))
        EXPECT_EQ(documented.count(subcommand), 1u) << "crplan " << subcommand << " is not in README.md's usage block";
}

TEST(DocsIndex, EveryPageOfDocsIsListed)
{
    const std::string index = readFile(sourceDir + "/docs/README.md");
    std::size_t pages = 0;
    for (const auto &entry : std::filesystem::directory_iterator(sourceDir + "/docs"))
    {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() != ".md" || name == "README.md")
            continue;
        ++pages;
        EXPECT_NE(index.find("](" + name + ")"), std::string::npos) << "docs/README.md does not list docs/" << name;
    }
    EXPECT_GE(pages, 10u);
}
