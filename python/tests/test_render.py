"""Renderer.render gives the arrays `glassbot render` writes for the same scene, pose and seed."""
import json
import threading

import cv2
import numpy as np
import pytest

import glassbot

SCENE = "tests/data/render/pane_room.yaml"


def test_frame_equals_what_the_cli_writes(cli, tmp_path):
    cli("render", SCENE, "--pose", "0.3,-0.2,10", "--size", "96x72", "--sensor", "webcam",
        "--seed", "7", "--out", str(tmp_path))
    frame = glassbot.Renderer(glassbot.Scene.load(SCENE), 96, 72, sensor="webcam").render(
        (0.3, -0.2, 10), seed=7)

    assert frame["rgb"].shape == (72, 96, 3) and frame["rgb"].dtype == np.uint8
    bgr = cv2.imread(str(tmp_path / "rgb.png"), cv2.IMREAD_UNCHANGED)
    np.testing.assert_array_equal(frame["rgb"], bgr[:, :, ::-1])  # RGB order
    mask = cv2.imread(str(tmp_path / "mask.png"), cv2.IMREAD_UNCHANGED)
    np.testing.assert_array_equal(frame["mask"], mask)
    assert mask.any(), "the pane is in view"
    np.testing.assert_array_equal(frame["labels"] == 2, mask == 255)
    for key in ("depth", "depth_opaque"):
        assert frame[key].dtype == np.float32
        mm = cv2.imread(str(tmp_path / f"{key}.png"), cv2.IMREAD_UNCHANGED)
        np.testing.assert_array_equal(np.minimum(np.round(frame[key] * 1000), 65535), mm)
    meta = json.loads((tmp_path / "meta.json").read_text())
    np.testing.assert_allclose(frame["X_WC"], np.array(meta["X_WC"]), atol=1e-12)
    assert frame["intrinsics"]["fx"] == pytest.approx(meta["intrinsics"]["fx"])


def test_default_pose_and_size_are_the_scenes():
    scene = glassbot.Scene.load(SCENE)
    assert scene.name == "pane_room" and scene.camera_size == (160, 120)
    assert scene.start == (0.0, 0.0, 0.0) and "pane" in scene.objects
    renderer = glassbot.Renderer(scene)
    a, b = renderer.render(), renderer.render(scene.start)
    assert a["rgb"].shape == (120, 160, 3)
    np.testing.assert_array_equal(a["rgb"], b["rgb"])


def test_frames_stay_valid_after_the_next_render():
    renderer = glassbot.Renderer(glassbot.Scene.load(SCENE), 64, 48)
    first = renderer.render((0, 0, 0))
    kept = first["rgb"].copy()
    renderer.render((0.5, 0.5, 40))
    np.testing.assert_array_equal(first["rgb"], kept)  # its own buffer, not the renderer's


def test_scene_errors_carry_the_loaders_message(tmp_path, cli):
    with pytest.raises(glassbot.Error, match="no/such/scene.yaml"):
        glassbot.Scene.load("no/such/scene.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("objects:\n  - {name: a, shape: box, size: [1, 1, -1]}\n")
    with pytest.raises(glassbot.Error) as error:
        glassbot.Scene.load(str(bad))
    from conftest import run_cli
    cli_result = run_cli("render", str(bad), "--out", str(tmp_path / "out"))
    assert cli_result.returncode == 2
    assert str(error.value) in cli_result.stderr + cli_result.stdout


def test_bad_arguments_raise_with_their_values():
    scene = glassbot.Scene.load(SCENE)
    with pytest.raises(glassbot.Error, match="size 10x-1: width and height must be whole"):
        glassbot.Renderer(scene, 10, -1)
    with pytest.raises(glassbot.Error, match="'dslr' is not one of clean, webcam"):
        glassbot.Renderer(scene, sensor="dslr")
    with pytest.raises(glassbot.Error, match="ripple"):
        glassbot.Renderer(scene, options={"ripple": 5})
    with pytest.raises(glassbot.Error, match="must be finite"):
        glassbot.Renderer(scene, 32, 24).render((float("nan"), 0, 0))


def test_python_threads_render_at_once():
    scene = glassbot.Scene.load(SCENE)
    expected = glassbot.Renderer(scene, 64, 48).render((0, 0, 5))["rgb"]
    results = []

    def work():
        renderer = glassbot.Renderer(scene, 64, 48)
        results.append(all(np.array_equal(renderer.render((0, 0, 5))["rgb"], expected)
                           for _ in range(5)))

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [True, True]
