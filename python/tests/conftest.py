"""Shared fixtures: the CLI the arrays are compared with, run from the source root."""
import os
import subprocess

import pytest


def run_cli(*args: str) -> subprocess.CompletedProcess:
    """Runs the glassbot executable of this build tree (GLASSBOT_CLI, set by CTest)."""
    cli = os.environ.get("GLASSBOT_CLI", "build/release/cli/glassbot")
    return subprocess.run([cli, *args], capture_output=True, text=True, check=False)


@pytest.fixture
def cli():
    def call(*args: str) -> subprocess.CompletedProcess:
        result = run_cli(*args)
        assert result.returncode == 0, result.stdout + result.stderr
        return result
    return call


@pytest.fixture
def tiny_spec(tmp_path):
    """A datagen spec of small office views (64x48), cheap to render."""
    spec = tmp_path / "spec.yaml"
    spec.write_text("image: {width: 64, height: 48}\n"
                    f"bases: [{os.getcwd()}/scenes/datagen/layouts/office.yaml]\n"
                    "glass: {p_none: 0.1, shapes: [pane, box], distance: [1, 3]}\n"
                    "sensor: {noise: [0, 2]}\n")
    return str(spec)
