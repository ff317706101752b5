"""Detector.detect gives the regions `glassbot detect` writes for the same image and seed."""
import json

import cv2
import numpy as np
import pytest

import glassbot

SCENE = "tests/data/render/pane_room.yaml"


@pytest.fixture(scope="module")
def frame():
    return glassbot.Renderer(glassbot.Scene.load(SCENE), 160, 120).render((0, 0, 0))


def test_crba_regions_equal_what_the_cli_writes(cli, tmp_path, frame):
    image = tmp_path / "view.png"
    cv2.imwrite(str(image), frame["rgb"][:, :, ::-1])
    cli("detect", str(image), "--detector", "crba", "--seed", "3", "--out", str(tmp_path / "out"))
    written = json.loads((tmp_path / "out" / "view.json").read_text())

    detection = glassbot.Detector("crba").detect(frame["rgb"], seed=3)
    assert detection["regions"] == written["regions"]
    assert detection["highlighted_count"] == written["highlighted_count"]
    assert detection["ratios"].shape == (3, 4)
    np.testing.assert_array_equal(detection["ratios"].ravel(),
                                  [r["ratio"] for r in written["regions"]])
    assert detection["probability"] is None  # crba scores nodes, not pixels
    assert len(detection["nodes"]["x"]) == sum(r["interior_nodes"] for r in written["regions"])


def test_truth_detector_reads_the_mask_and_gives_its_probability_map(frame):
    detection = glassbot.Detector("truth").detect(truth=frame["mask"])
    p = detection["probability"]
    assert p.dtype == np.float32 and p.shape == frame["mask"].shape
    np.testing.assert_array_equal(p >= 0.5, frame["mask"] > 0)
    # a region's ratio is its share of glass pixels
    for (x, y, w, h), ratio in zip(detection["boxes"].reshape(-1, 4),
                                   detection["ratios"].ravel()):
        assert ratio == pytest.approx(np.mean(p[y:y + h, x:x + w] >= 0.5))
    assert detection["highlighted"].any()


def test_bad_names_models_and_images_raise_with_their_messages(tmp_path, frame):
    with pytest.raises(glassbot.Error, match="'oracle'.*truth"):
        glassbot.Detector("oracle")
    with pytest.raises(glassbot.Error, match="model=: is the reward model of crba"):
        glassbot.Detector("truth", model="detector/models/default.json")
    with pytest.raises(glassbot.Error, match="no/such/model.onnx"):
        glassbot.Detector("onnx:no/such/model.onnx")
    broken = tmp_path / "model.json"
    broken.write_text("{")
    with pytest.raises(glassbot.Error, match=str(broken)):
        glassbot.Detector("crba", model=str(broken))
    with pytest.raises(glassbot.Error, match=r"shape \(height, width, 3\), got shape \(120, 160\)"):
        glassbot.Detector("crba").detect(frame["mask"])
    with pytest.raises(glassbot.Error, match="truth"):
        glassbot.Detector("truth").detect(frame["rgb"])
