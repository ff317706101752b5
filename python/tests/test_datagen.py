"""DatagenStream gives the images `glassbot datagen` writes, repeats itself for a seed and
splits its indices over torch DataLoader workers."""
import json

import cv2
import numpy as np
import pytest

import glassbot


def test_samples_equal_what_the_cli_writes(cli, tmp_path, tiny_spec):
    out = tmp_path / "set"
    cli("datagen", tiny_spec, "--out", str(out), "--count", "3", "--seed", "5")
    meta = [json.loads(line) for line in (out / "meta.jsonl").read_text().splitlines()]
    stream = glassbot.DatagenStream(tiny_spec, seed=5, count=3)
    assert len(stream) == 3
    for i, (image, mask) in enumerate(stream):
        name = f"{i:06d}.png"
        assert image.shape == (48, 64, 3) and image.dtype == np.uint8
        np.testing.assert_array_equal(image, cv2.imread(str(out / "images" / name))[:, :, ::-1])
        np.testing.assert_array_equal(mask, cv2.imread(str(out / "masks" / name), 0))
        sample = stream[i]
        np.testing.assert_array_equal(
            sample["labels"], cv2.imread(str(out / "labels" / name), cv2.IMREAD_UNCHANGED))
        assert sample["meta"] == meta[i]
    assert i == 2


def test_the_stream_repeats_itself_for_a_seed(tiny_spec):
    def images(seed, start=0):
        stream = glassbot.DatagenStream(tiny_spec, seed=seed, count=4, start=start)
        return [image for image, _ in stream]
    first, again, other = images(1), images(1), images(2)
    for a, b in zip(first, again):
        np.testing.assert_array_equal(a, b)
    assert any(not np.array_equal(a, b) for a, b in zip(first, other))
    # each sample is a function of its index alone: the order it is asked in does not matter
    np.testing.assert_array_equal(images(1, start=2)[0], first[2])
    stream = glassbot.DatagenStream(tiny_spec, seed=1)
    np.testing.assert_array_equal(stream.sample(3)["image"], first[3])
    np.testing.assert_array_equal(stream.sample(0)["image"], first[0])


def test_an_endless_stream_and_bad_specs(tmp_path, tiny_spec):
    stream = iter(glassbot.DatagenStream(tiny_spec, seed=1))  # count None: no end
    for _ in range(5):
        next(stream)
    bad = tmp_path / "bad.yaml"
    bad.write_text("image: {width: 64, height: 48}\nbases: [nowhere.yaml]\n")
    with pytest.raises(glassbot.Error, match="nowhere.yaml"):
        glassbot.DatagenStream(str(bad))
    with pytest.raises(glassbot.Error, match="index -1"):
        glassbot.DatagenSampler(tiny_spec, 1).sample(-1)


def index_and_image(sample: dict):
    return sample["index"], sample["image"]


def test_torch_workers_share_out_the_indices(tiny_spec):
    torch = pytest.importorskip("torch")
    from glassbot.torch_data import DatagenDataset

    data = DatagenDataset(tiny_spec, seed=3, count=6, transform=index_and_image)
    assert isinstance(data, torch.utils.data.IterableDataset)
    # spawned: this process has rendered, and a forked child would inherit llvmpipe's state
    # without its threads
    loader = torch.utils.data.DataLoader(data, batch_size=None, num_workers=2,
                                         multiprocessing_context="spawn")
    seen = {int(index): np.asarray(image) for index, image in loader}
    assert sorted(seen) == list(range(6))  # every index once over both workers
    alone = glassbot.DatagenStream(tiny_spec, seed=3)
    for index, image in seen.items():
        np.testing.assert_array_equal(image, alone.sample(index)["image"])
