#include "crplan/teleop/TeleopMapping.hpp"

#include "crplan/io/YamlFields.hpp"

#include <cmath>

namespace crplan
{
    namespace
    {
        void readIndex(const yaml::Field &parent, const char *key, int &index, int lowest = 0)
        {
            if (!parent.has(key))
                return;
            const yaml::Field field = parent.child(key);
            index = field.toInt();
            if (index < lowest)
                field.fail("must be an index >= " + std::to_string(lowest));
        }

        void readDouble(const yaml::Field &parent, const char *key, double &value)
        {
            if (parent.has(key))
                value = parent.child(key).toDouble();
        }

        void readAxes(const yaml::Field &axes, InputMapping &mapping)
        {
            axes.expectKeys({"x", "y", "throttle"});
            readIndex(axes, "x", mapping.stickX);
            readIndex(axes, "y", mapping.stickY);
            readIndex(axes, "throttle", mapping.throttle, -1);
        }

        void readAxisCalibration(const yaml::Field &field, AxisCalibration &calibration)
        {
            field.expectKeys({"centre", "range", "dead_zone"});
            readDouble(field, "centre", calibration.centre);
            if (field.has("range"))
                calibration.range = field.child("range").toPositive();
            if (field.has("dead_zone"))
                calibration.deadZone = field.child("dead_zone").toNonNegative();
            if (!(calibration.deadZone < 0.5 * calibration.range))
                field.fail("dead_zone must be below half the range");
        }

        void readCalibration(const yaml::Field &field, InputMapping &mapping)
        {
            field.expectKeys({"x", "y", "throttle"});
            if (field.has("x"))
                readAxisCalibration(field.child("x"), mapping.xCalibration);
            if (field.has("y"))
                readAxisCalibration(field.child("y"), mapping.yCalibration);
            if (field.has("throttle"))
            {
                const yaml::Field throttle = field.child("throttle");
                throttle.expectKeys({"min", "max"});
                readDouble(throttle, "min", mapping.throttleCalibration.min);
                readDouble(throttle, "max", mapping.throttleCalibration.max);
                if (!(mapping.throttleCalibration.min < mapping.throttleCalibration.max))
                    throttle.fail("min must be below max");
            }
        }

        void readMounting(const yaml::Field &field, Mounting &mounting)
        {
            field.expectKeys({"angle_deg", "flip_y"});
            if (field.has("angle_deg"))
                mounting.angle = field.child("angle_deg").toDouble() * (M_PI / 180.0); // π/180 first: DBL_MAX·π overflows
            if (field.has("flip_y"))
                mounting.flipY = field.child("flip_y").toBool();
        }

        void readButtons(const yaml::Field &field, InputMapping &mapping)
        {
            field.expectKeys({"base_up", "base_down", "grow", "shrink", "mode"});
            const char *names[] = {"base_up", "base_down", "grow", "shrink"};
            for (std::size_t b = 0; b < 4; ++b)
                readIndex(field, names[b], mapping.selectionButtons[b]);
            readIndex(field, "mode", mapping.modeButton);
        }

        void readHatModes(const yaml::Field &field, TeleopSettings &settings)
        {
            const char *directions[] = {"up",   "up_right",  "right", "down_right",
                                        "down", "down_left", "left",  "up_left"};
            field.expectKeys({"up", "up_right", "right", "down_right", "down", "down_left", "left", "up_left"});
            settings.hatModes.fill(std::nullopt);
            for (std::size_t d = 0; d < 8; ++d)
                if (field.has(directions[d]))
                {
                    const yaml::Field mode = field.child(directions[d]);
                    settings.hatModes[d] = parseTeleopMode(mode.toString(), mode.path());
                }
        }

        void readSteps(const yaml::Field &field, TeleopSettings &settings)
        {
            field.expectKeys({"delta", "delta_kappa", "delta_phi", "length", "pull_gain"});
            const auto nonNegative = [&](const char *key, double &value)
            {
                if (field.has(key))
                    value = field.child(key).toNonNegative();
            };
            nonNegative("delta", settings.steps.delta);
            nonNegative("delta_kappa", settings.steps.deltaKappa);
            nonNegative("delta_phi", settings.steps.deltaPhi);
            nonNegative("length", settings.lengthStep);
            nonNegative("pull_gain", settings.pullGain);
            if (settings.pullGain > 0.5)
                field.child("pull_gain").fail("must be at most 0.5");
        }

        TeleopMapping teleopMappingFrom(const yaml::Field &root)
        {
            root.expectKeys({"axes", "calibration", "mounting", "buttons", "hat_modes", "mode", "steps"});
            TeleopMapping mapping;
            if (root.has("axes"))
                readAxes(root.child("axes"), mapping.input);
            if (root.has("calibration"))
                readCalibration(root.child("calibration"), mapping.input);
            if (root.has("mounting"))
                readMounting(root.child("mounting"), mapping.input.mounting);
            if (root.has("buttons"))
                readButtons(root.child("buttons"), mapping.input);
            if (root.has("hat_modes"))
                readHatModes(root.child("hat_modes"), mapping.settings);
            if (root.has("mode"))
            {
                const yaml::Field mode = root.child("mode");
                mapping.settings.mode = parseTeleopMode(mode.toString(), mode.path());
            }
            if (root.has("steps"))
                readSteps(root.child("steps"), mapping.settings);
            return mapping;
        }
    } // namespace

    TeleopMapping loadTeleopMapping(const std::string &path)
    {
        return teleopMappingFrom(yaml::loadFile(path));
    }

    TeleopMapping parseTeleopMapping(const std::string &text, const std::string &name)
    {
        return teleopMappingFrom(yaml::loadText(text, name));
    }
} // namespace crplan
