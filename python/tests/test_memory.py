"""Rendering 10 000 frames does not grow the process: every frame's arrays are freed with them."""
import numpy as np

import glassbot


def rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_rendering_ten_thousand_frames_does_not_grow_the_process():
    scene = glassbot.Scene.load("tests/data/render/pane_room.yaml")
    renderer = glassbot.Renderer(scene, 64, 48, options={"reflections": False})
    detector = glassbot.Detector("truth")
    for i in range(300):  # allocator and GL warm-up
        renderer.render((0, 0, i % 30))
    before = rss_bytes()
    glass = 0
    for i in range(10_000):
        frame = renderer.render((0.1 * (i % 7), 0, i % 30), seed=i)
        glass += int(frame["mask"].any())
        if i % 10 == 0:
            detector.detect(truth=frame["mask"])
    grown = rss_bytes() - before
    # a frame is 64 * 48 * 15 bytes = 46 KB: 10 000 kept would be 460 MB
    assert grown < 8 * 2**20, f"RSS grew by {grown / 2**20:.1f} MB over 10 000 frames"
    assert glass > 1000  # the frames were real renders of the pane
