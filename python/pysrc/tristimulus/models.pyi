from ._types import ArrayLike, NDArrayFloat

__all__ = ["XYZ_to_Lab"]

def XYZ_to_Lab(XYZ: ArrayLike, illuminant: ArrayLike = ...) -> NDArrayFloat: ...
