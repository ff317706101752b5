"""glassbot from Python: scenes, renders, detections, episodes and data streams as NumPy arrays.

Thin over the C++ library the `glassbot` command calls (see the README); every error is a
glassbot.Error carrying the library's message.
"""
from ._glassbot import (  # noqa: F401
    DatagenSampler,
    Detector,
    Error,
    Renderer,
    Scene,
    replay_sweep_episode,
    run_episode,
    run_sweep,
)
from .datagen import DatagenStream  # noqa: F401
