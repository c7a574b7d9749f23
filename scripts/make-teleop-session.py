#!/usr/bin/env python3
"""Writes examples/teleop_session.csv: one minute of joystick input at 100 ticks per second that
uses every mode and every section button, in the recorded-input format of docs/teleoperation.md
§10 (axis0 = stick x, axis1 = stick y, axis2 = throttle; buttons base up, base down, grow, shrink,
mode; SDL hat bits), for examples/teleop_mapping.yaml. Deterministic: the same file every run."""
import math
import random
import sys

RATE = 100
FULL = 32767
BUTTONS = {"base_up": 0, "base_down": 1, "grow": 2, "shrink": 3, "mode": 4}
HAT = {"up": 1, "right": 2, "down": 4}

rng = random.Random(15)
ticks = []  # [x, y, throttle, buttons..., hat]


def jitter():
    """A real stick never rests exactly on its centre: noise well inside the dead zone."""
    return rng.randint(-250, 250)


def hold(seconds, stick=lambda t: (0.0, 0.0), throttle=lambda t: 0.5, pressed=(), hat=0):
    """`seconds` of ticks with the stick at stick(t) (normalised, t from 0 to 1 over the span)."""
    count = int(round(seconds * RATE))
    for n in range(count):
        t = n / max(count - 1, 1)
        x, y = stick(t)
        z = throttle(t)
        buttons = [0] * len(BUTTONS)
        for name in pressed:
            buttons[BUTTONS[name]] = 1
        raw_throttle = round(FULL - z * 2 * FULL) + jitter() // 5
        ticks.append([round(x * FULL) + jitter(), round(y * FULL) + jitter(), raw_throttle] + buttons + [hat])


def press(button):
    """A press and release, as fingers do: held for 0.15 s, then 0.35 s of rest."""
    hold(0.15, pressed=(button,))
    hold(0.35)


def choose_mode(direction):
    """Hold the mode button, tap the hat, let go."""
    hold(0.2, pressed=("mode",))
    hold(0.2, pressed=("mode",), hat=HAT[direction])
    hold(0.1, pressed=("mode",))
    hold(0.5)


def ramp(peak):
    """0 → peak → 0 over the span, smoothly (a push and release)."""
    return lambda t: peak * math.sin(math.pi * t)


hold(2.0)                                                          # at rest, coupled velocity
hold(6.0, stick=lambda t: (0.6 * math.sin(2 * math.pi * t), 0.6 * math.sin(math.pi * t)))
press("grow")                                                      # sections 1-2
hold(5.0, stick=lambda t: (0.0, ramp(0.8)(t) if t < 0.5 else -ramp(0.8)(t)))
choose_mode("right")                                               # independent velocity
hold(4.0, stick=lambda t: (ramp(0.9)(t), 0.0))
hold(3.5, stick=lambda t: (0.0, ramp(1.0)(t)))
press("base_up")                                                   # sections 2-3
hold(4.5, stick=lambda t: (ramp(0.7)(t), -ramp(0.7)(t)))
choose_mode("down")                                                # position
hold(6.5, stick=lambda t: (0.5 * math.cos(2 * math.pi * t) * math.sin(math.pi * t),
                           0.5 * math.sin(2 * math.pi * t) * math.sin(math.pi * t)))
press("shrink")                                                    # section 2
press("base_up")                                                   # section 3
hold(5.0, stick=lambda t: (0.0, ramp(0.4)(t)), throttle=lambda t: 0.5 + 0.3 * math.sin(math.pi * t))
choose_mode("up")                                                  # coupled velocity
press("base_down")
press("base_down")                                                 # section 1
press("grow")
press("grow")                                                      # sections 1-3
hold(9.0, stick=lambda t: (ramp(0.5)(t), ramp(0.3)(t)))
hold(60.0 - len(ticks) / RATE)                                     # rest to the minute

sys.stdout.write("# One minute of recorded joystick input (scripts/make-teleop-session.py); "
                 "mapping: examples/teleop_mapping.yaml\n")
sys.stdout.write(",".join([f"axis{a}" for a in range(3)] + [f"button{b}" for b in range(len(BUTTONS))] + ["hat"]) + "\n")
for tick in ticks:
    sys.stdout.write(",".join(str(v) for v in tick) + "\n")
