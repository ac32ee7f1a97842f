"""Writes js_event records (linux/joystick.h: u32 time, s16 value, u8 type, u8 number) to a
FIFO in timed groups, as a joystick would: js_feed.py FIFO."""
import struct
import sys
import time

JS_BUTTON, JS_AXIS, JS_INIT = 0x01, 0x02, 0x80
GROUPS = [
    [(JS_AXIS | JS_INIT, 0, 0), (JS_AXIS | JS_INIT, 1, 0), (JS_BUTTON | JS_INIT, 1, 0)],
    [(JS_BUTTON, 1, 1)],                         # button 1: skate forward
    [(JS_BUTTON, 1, 0), (JS_AXIS, 1, -32767)],   # stick fully up: 0.5 m/s
    [(JS_AXIS, 0, -16384)],                      # half left: (0.5 - 0.1) / 0.9 * 0.5 rad/s
    [(JS_AXIS, 1, 0), (JS_AXIS, 0, 0)],          # released
]
with open(sys.argv[1], "wb", buffering=0) as f:
    for i, group in enumerate(GROUPS):
        for type_, number, value in group:
            f.write(struct.pack("<IhBB", i * 400, value, type_, number))
        time.sleep(0.4)
