"""DatagenStream: the samples of a datagen spec rendered on the fly, image i a pure function of
(spec, seed, i): the image `glassbot datagen SPEC --seed SEED` writes as images/00000i.png."""
from __future__ import annotations

import os
import sys
from typing import Any, Callable, Iterator, Optional

from ._glassbot import DatagenSampler


def _worker_split() -> tuple[int, int]:
    """(worker id, worker count) inside a torch DataLoader worker, else (0, 1)."""
    torch = sys.modules.get("torch")
    if torch is None:  # no DataLoader without torch imported
        return 0, 1
    info = torch.utils.data.get_worker_info()
    return (0, 1) if info is None else (info.id, info.num_workers)


class DatagenStream:
    """Samples start, start + 1, ... (count of them, or without end when count is None).

    Iterating yields transform(sample) for each, by default the pair (image RGB uint8 HxWx3,
    mask uint8 HxW, 255 = glass); stream[i] is the whole sample dict (image, mask, labels,
    depth, meta) of index start + i. Inside torch DataLoader workers, worker k of n takes the
    indices start + k, start + k + n, ...: together they give every index once, and the
    order of each worker does not depend on the others. Each process renders with its own
    renderer, made on first use (so a forked worker never shares its parent's GL context).
    A process that has rendered already (any Renderer, stream or episode) must start its
    workers with multiprocessing_context="spawn": a forked child inherits llvmpipe's state
    without its rasteriser threads and hangs on its first frame.
    """

    def __init__(self, spec: str, seed: int = 1, count: Optional[int] = None, start: int = 0,
                 transform: Optional[Callable[[dict], Any]] = None) -> None:
        if count is not None and count < 0:
            raise ValueError(f"DatagenStream: count {count} must be >= 0 or None")
        if start < 0:
            raise ValueError(f"DatagenStream: start {start} must be >= 0")
        self.spec, self.seed, self.count, self.start = spec, seed, count, start
        self.transform = transform
        self._sampler: Optional[DatagenSampler] = None
        self._pid = -1
        self._sampler_here()  # a bad spec fails now, with its message

    def _sampler_here(self) -> DatagenSampler:
        if self._sampler is None or self._pid != os.getpid():
            self._sampler = DatagenSampler(self.spec, self.seed)
            self._pid = os.getpid()
        return self._sampler

    def __getstate__(self) -> dict:  # pickled to spawned workers without the renderer
        state = dict(self.__dict__)
        state["_sampler"], state["_pid"] = None, -1
        return state

    def sample(self, index: int) -> dict:
        """The sample of absolute index `index` (not offset by start)."""
        return self._sampler_here().sample(index)

    def __len__(self) -> int:
        if self.count is None:
            raise TypeError("DatagenStream without a count has no length")
        return self.count

    def __getitem__(self, i: int) -> dict:
        if i < 0 or (self.count is not None and i >= self.count):
            raise IndexError(f"DatagenStream: index {i} out of range (count {self.count})")
        return self.sample(self.start + i)

    def __iter__(self) -> Iterator[Any]:
        worker, workers = _worker_split()
        i = worker
        while self.count is None or i < self.count:
            s = self.sample(self.start + i)
            yield self.transform(s) if self.transform else (s["image"], s["mask"])
            i += workers
