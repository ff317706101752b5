"""run_episode gives the summary.json and trajectory.csv `glassbot run` writes; sweeps run
through the sweep runner and give `glassbot sweep`'s episodes."""
import csv
import json

import numpy as np
import pytest

import glassbot

SCENE = "scenes/two_panes_gap.yaml"
TIMINGS = ("timing_ms", "wall_s", "real_time_factor")  # wall-clock, differ run to run


def without_timings(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in TIMINGS}


@pytest.mark.parametrize("controller", ["turn", "planner"])
def test_episode_equals_what_the_cli_writes(cli, tmp_path, controller):
    cli("run", SCENE, "--detector", "truth", "--controller", controller, "--seed", "4",
        "--max-time", "4", "--out", str(tmp_path))
    result = glassbot.run_episode(glassbot.Scene.load(SCENE), detector="truth",
                                  controller=controller, seed=4, max_time=4)

    written = json.loads((tmp_path / "summary.json").read_text())
    assert without_timings(result["summary"]) == without_timings(written)
    rows = list(csv.DictReader(open(tmp_path / "trajectory.csv")))
    trajectory = result["trajectory"]
    assert len(rows) == len(trajectory["t"]) == written["frames"] > 30
    for key, decimals in (("t", 4), ("x", 5), ("y", 5), ("yaw", 5), ("v", 4), ("omega", 4),
                          ("odom_x", 5), ("odom_y", 5), ("odom_yaw", 5)):
        np.testing.assert_allclose(trajectory[key], [float(r[key]) for r in rows],
                                   atol=0.6 * 10.0 ** -decimals, rtol=0)
    assert list(trajectory["state"]) == [r["state"] for r in rows]
    np.testing.assert_array_equal(trajectory["highlighted"], [int(r["highlighted"]) for r in rows])


def test_same_seed_same_episode():
    scene = glassbot.Scene.load(SCENE)
    a = glassbot.run_episode(scene, detector="none", seed=2, max_time=2)
    b = glassbot.run_episode(scene, detector="none", seed=2, max_time=2)
    assert without_timings(a["summary"]) == without_timings(b["summary"])
    np.testing.assert_array_equal(a["trajectory"]["x"], b["trajectory"]["x"])


def test_odometry_noise_is_drawn_from_the_seed_as_the_cli_draws_it(cli, tmp_path):
    cli("run", SCENE, "--detector", "truth", "--controller", "planner", "--seed", "3",
        "--max-time", "3", "--odometry-noise", "0.05", "--sensor", "webcam", "--out", str(tmp_path))
    scene = glassbot.Scene.load(SCENE)
    noisy = [glassbot.run_episode(scene, detector="truth", controller="planner", seed=seed,
                                  max_time=3, odometry_noise=0.05, sensor="webcam")
             for seed in (3, 4)]
    written = json.loads((tmp_path / "summary.json").read_text())
    assert without_timings(noisy[0]["summary"]) == without_timings(written)
    assert not np.array_equal(noisy[0]["trajectory"]["x"], noisy[1]["trajectory"]["x"])
    with pytest.raises(glassbot.Error, match="odometry_noise"):
        glassbot.run_episode(scene, odometry_noise=0.9)
    with pytest.raises(glassbot.Error, match="fisheye"):
        glassbot.run_episode(scene, sensor="fisheye")


def test_bad_agents_and_options_raise_with_their_messages():
    scene = glassbot.Scene.load(SCENE)
    with pytest.raises(glassbot.Error, match="'dancer' is not one of.*turn"):
        glassbot.run_episode(scene, controller="dancer")
    with pytest.raises(glassbot.Error, match="'blind'.*none"):
        glassbot.run_episode(scene, detector="blind")
    with pytest.raises(glassbot.Error, match="no_such_field"):
        glassbot.run_episode(scene, controller_options={"no_such_field": 1})
    with pytest.raises(glassbot.Error, match="max_speed"):
        glassbot.run_episode(scene, controller="planner", planner_options={"max_speed": -1})
    with pytest.raises(glassbot.Error, match="model=: is the reward model of crba"):
        glassbot.run_episode(scene, detector="none", model="detector/models/default.json")


def test_sweep_runs_through_the_runner_as_the_cli_does(cli, tmp_path):
    sweep = "tests/data/sweeps/tiny_grid.yaml"
    cli("sweep", sweep, "--out", str(tmp_path / "cli"), "--shard", "1/4", "--quiet")
    summary = glassbot.run_sweep(sweep, str(tmp_path / "py"), shard=(1, 4))
    assert summary["ran"] == summary["episodes"] == 3 and summary["errors"] == 0

    def episodes(d):
        lines = (tmp_path / d / "episodes.jsonl").read_text().splitlines()
        return sorted((without_timings(json.loads(line)) for line in lines),
                      key=lambda e: e["id"])
    assert episodes("py") == episodes("cli")

    replay = glassbot.replay_sweep_episode(sweep, 1)
    first = episodes("py")[0]
    assert first["id"] == 1
    assert replay["summary"]["outcome"] == first["outcome"]
    assert replay["summary"]["frames"] == first["frames"]


def test_an_episode_releases_the_gil_for_other_python_threads():
    import threading
    scene = glassbot.Scene.load(SCENE)
    started, done = [], []

    def episode():
        started.append(True)
        done.append(glassbot.run_episode(scene, detector="truth", max_time=2))

    worker = threading.Thread(target=episode)
    worker.start()
    spins = 0
    while worker.is_alive():
        if started and not done:  # counts only while the episode runs and leaves the GIL free
            spins += 1
    worker.join()
    assert done and done[0]["summary"]["frames"] > 10
    assert spins > 10_000
