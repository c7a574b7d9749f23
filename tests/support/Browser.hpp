#pragma once
// Opens pages in headless Chromium (CRPLAN_CHROMIUM, Debian's chromium) with WebGL through its software
// renderer, for the viewer tests: the DOM after the page has run, its console messages, a screenshot.
#include "CliRunner.hpp"
#include "Files.hpp"

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace crplan::test
{
    struct BrowserRun
    {
        CliResult result;
        std::string dom; ///< the document after the page ran (Chromium's --dump-dom)

        /// The page's console messages (errors, failed loads, console.log …), one per entry.
        std::vector<std::string> console() const
        {
            std::vector<std::string> messages;
            std::istringstream log(result.err);
            for (std::string line; std::getline(log, line);)
                if (const auto at = line.find(":CONSOLE"); at != std::string::npos)
                    messages.push_back(line.substr(line.find(']', at) + 2));
            return messages;
        }

        /// The text of the element with this id (the first one), or "" without it.
        std::string elementText(const std::string &id) const
        {
            const auto open = dom.find("id=\"" + id + "\"");
            if (open == std::string::npos)
                return "";
            const auto begin = dom.find('>', open) + 1;
            return dom.substr(begin, dom.find('<', begin) - begin);
        }
    };

    /// Opens `url` at width × height CSS pixels (device scale 1) and returns the DOM once it has
    /// loaded and run for `virtualMilliseconds` of virtual time, writing a screenshot to `png`
    /// when given. With virtualMilliseconds = 0 the page's clock is real (for timing) and the DOM
    /// is taken at its load event. A hung browser is ended after two minutes.
    inline BrowserRun openInBrowser(const std::string &url, int width, int height, const std::string &png = "",
                                    int virtualMilliseconds = 3000)
    {
        const TempDir profile;
        std::vector<std::string> argv{"timeout",
                                      "120",
                                      CRPLAN_CHROMIUM,
                                      "--headless",
                                      "--no-sandbox",
                                      "--use-angle=swiftshader",
                                      "--enable-unsafe-swiftshader",
                                      "--window-size=" + std::to_string(width) + "," + std::to_string(height),
                                      "--force-device-scale-factor=1",
                                      "--user-data-dir=" + profile.path().string(),
                                      "--enable-logging=stderr",
                                      "--v=0",
                                      "--dump-dom"};
        if (virtualMilliseconds > 0)
            argv.push_back("--virtual-time-budget=" + std::to_string(virtualMilliseconds));
        if (!png.empty())
            argv.push_back("--screenshot=" + png);
        argv.push_back(url);
        BrowserRun run;
        run.result = runCommand(argv);
        run.dom = run.result.out;
        return run;
    }
} // namespace crplan::test
