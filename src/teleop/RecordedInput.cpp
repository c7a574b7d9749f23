#include "crplan/teleop/RecordedInput.hpp"

#include "crplan/core/Error.hpp"
#include "crplan/core/InputBounds.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace crplan
{
    namespace
    {
        std::vector<std::string> splitCommas(const std::string &line)
        {
            std::vector<std::string> fields;
            std::stringstream in(line);
            std::string field;
            while (std::getline(in, field, ','))
                fields.push_back(field);
            if (!line.empty() && line.back() == ',')
                fields.emplace_back();
            return fields;
        }

        double number(const std::string &text, const std::string &where)
        {
            char *end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            // To the field's end, not to its first NUL: "5\0garbage" is no number.
            if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
                throw InputError(where + ": " + bounds::quoted(text) + " is not a finite number");
            return value;
        }

        /// The next line without its '\n' (and '\r'); false at the end of the input. InputError
        /// naming the line (`where`) when it is longer than bounds::csvLineBytes, before reading on.
        bool readLine(std::istream &in, std::string &line, const std::string &where)
        {
            using traits = std::char_traits<char>;
            std::streambuf &bytes = *in.rdbuf();
            line.clear();
            int c = bytes.sbumpc();
            if (c == traits::eof())
                return false;
            for (; c != traits::eof() && c != '\n'; c = bytes.sbumpc())
            {
                if (line.size() == bounds::csvLineBytes)
                    throw InputError(where + ": longer than " + std::to_string(bounds::csvLineBytes) +
                                     " bytes (it starts " + bounds::quoted(line) + ")");
                line.push_back(char(c));
            }
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            return true;
        }

        /// The header's axis and button counts; InputError unless it is exactly the documented form.
        std::pair<std::size_t, std::size_t> readHeader(const std::string &line, const std::string &where)
        {
            const auto fields = splitCommas(line);
            std::size_t axes = 0;
            while (axes < fields.size() && fields[axes] == "axis" + std::to_string(axes))
                ++axes;
            std::size_t buttons = 0;
            while (axes + buttons < fields.size() && fields[axes + buttons] == "button" + std::to_string(buttons))
                ++buttons;
            if (axes + buttons + 1 != fields.size() || fields.back() != "hat")
                throw InputError(where + ": expected the header axis0,…,button0,…,hat, got " + bounds::quoted(line));
            return {axes, buttons};
        }
    } // namespace

    std::vector<RawTick> readRecordedInput(std::istream &in, const std::string &source)
    {
        std::string line;
        std::size_t lineNumber = 0;
        std::pair<std::size_t, std::size_t> counts{0, 0};
        bool headerSeen = false;
        std::vector<RawTick> ticks;
        while (readLine(in, line, source + ":" + std::to_string(lineNumber + 1)))
        {
            ++lineNumber;
            if (line.empty() || line[0] == '#')
                continue;
            const std::string where = source + ":" + std::to_string(lineNumber);
            if (!headerSeen)
            {
                counts = readHeader(line, where);
                headerSeen = true;
                continue;
            }
            const auto fields = splitCommas(line);
            const auto [axes, buttons] = counts;
            if (fields.size() != axes + buttons + 1)
                throw InputError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                                 std::to_string(axes + buttons + 1));
            RawTick tick;
            for (std::size_t a = 0; a < axes; ++a)
                tick.axes.push_back(number(fields[a], where + ": axis" + std::to_string(a)));
            for (std::size_t b = 0; b < buttons; ++b)
            {
                const std::string &field = fields[axes + b];
                if (field != "0" && field != "1")
                    throw InputError(where + ": button" + std::to_string(b) + ": " + bounds::quoted(field) +
                                     " is not 0 or 1");
                tick.buttons.push_back(field == "1");
            }
            const double hat = number(fields.back(), where + ": hat");
            if (hat != std::floor(hat) || hat < 0.0 || hat > 15.0)
                throw InputError(where + ": hat: " + bounds::quoted(fields.back()) + " is not a hat bit mask 0-15");
            tick.hatBits = int(hat);
            if (ticks.size() == bounds::trajectorySamples)
                throw InputError(where + ": more than " + std::to_string(bounds::trajectorySamples) +
                                 " ticks, the most one recorded input may have (one trajectory sample each)");
            ticks.push_back(std::move(tick));
        }
        if (!headerSeen)
            throw InputError(source + ": no header line (axis0,…,button0,…,hat)");
        return ticks;
    }

    std::string recordedInputHeader(std::size_t axes, std::size_t buttons)
    {
        std::string out;
        for (std::size_t a = 0; a < axes; ++a)
            out += "axis" + std::to_string(a) + ",";
        for (std::size_t b = 0; b < buttons; ++b)
            out += "button" + std::to_string(b) + ",";
        return out + "hat\n";
    }

    std::string recordedInputLine(const RawTick &tick)
    {
        std::string out;
        char text[32];
        for (const double value : tick.axes)
        {
            std::snprintf(text, sizeof text, "%.10g,", value);
            out += text;
        }
        for (const bool pressed : tick.buttons)
            out += pressed ? "1," : "0,";
        return out + std::to_string(tick.hatBits) + "\n";
    }
} // namespace crplan
