// Recorded input files (docs/teleoperation.md §10): reading, writing back, and errors naming the line.
#include "InputErrors.hpp"

#include "crplan/teleop/RecordedInput.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace crplan
{
    namespace
    {
        std::vector<RawTick> read(const std::string &text)
        {
            std::istringstream in(text);
            return readRecordedInput(in, "session.csv");
        }

        TEST(RecordedInput, ReadsTicksAndSkipsComments)
        {
            const auto ticks =
                read("# a comment\naxis0,axis1,button0,button1,hat\n-120,32767,0,1,3\n\n0.5,-4,1,0,0\r\n");
            ASSERT_EQ(ticks.size(), 2u);
            EXPECT_EQ(ticks[0].axes, (std::vector<double>{-120.0, 32767.0}));
            EXPECT_EQ(ticks[0].buttons, (std::vector<bool>{false, true}));
            EXPECT_EQ(ticks[0].hatBits, 3);
            EXPECT_EQ(ticks[1].axes[0], 0.5);
            EXPECT_EQ(ticks[1].buttons[0], true);
        }

        TEST(RecordedInput, WritingAndReadingBackIsTheSame)
        {
            const RawTick tick{{-32768.0, 0.125, 17.0}, {true, false, true}, 9};
            const auto back = read(recordedInputHeader(3, 3) + recordedInputLine(tick));
            ASSERT_EQ(back.size(), 1u);
            EXPECT_EQ(back[0].axes, tick.axes);
            EXPECT_EQ(back[0].buttons, tick.buttons);
            EXPECT_EQ(back[0].hatBits, tick.hatBits);
        }

        TEST(RecordedInput, ErrorsNameTheLineAndTheField)
        {
            test::expectInputError([] { read("x,y,hat\n"); }, {"session.csv:1", "header"});
            test::expectInputError([] { read(""); }, {"no header"});
            test::expectInputError([] { read("axis0,button0,hat\n1,0\n"); }, {"session.csv:2", "2 fields"});
            test::expectInputError([] { read("axis0,button0,hat\nnan,0,0\n"); }, {"axis0", "nan"});
            test::expectInputError([] { read("axis0,button0,hat\n1,2,0\n"); }, {"button0", "'2'"});
            test::expectInputError([] { read("axis0,button0,hat\n1,1,16\n"); }, {"hat"});
            test::expectInputError([] { read("axis0,button0,hat\n1,1,1.5\n"); }, {"hat"});
        }
    } // namespace
} // namespace crplan
