"""Stubs of tristimulus.render."""

import os
from typing import Literal, Union, overload

from ._types import NDArrayFloat

__all__ = ["MAX_SPP", "render"]

MAX_SPP: int

WavelengthChoice = Union[Literal[1, 2, 4, 8, 16], Literal["adaptive", "rgb"]]

@overload
def render(
    scene: Union[str, os.PathLike[str]],
    spp: int | None = None,
    seed: int | None = None,
    threads: int | None = None,
    output: Literal["rgb", "xyz"] = "rgb",
    *,
    wavelengths: WavelengthChoice | None = None,
    density: Literal["visible", "emission"] | None = None,
    spectral_bins: None = None,
    defines: dict[str, object] | None = None,
    max_film_memory: int | None = None,
) -> NDArrayFloat: ...
@overload
def render(
    scene: Union[str, os.PathLike[str]],
    spp: int | None = None,
    seed: int | None = None,
    threads: int | None = None,
    *,
    output: Literal["spectral"],
    wavelengths: WavelengthChoice | None = None,
    density: Literal["visible", "emission"] | None = None,
    spectral_bins: tuple[float, float, int] | None = None,
    defines: dict[str, object] | None = None,
    max_film_memory: int | None = None,
) -> tuple[NDArrayFloat, NDArrayFloat]: ...
