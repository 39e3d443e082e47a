"""Reading the renders the report scripts compare: linear RGB from an EXR (or any OpenImageIO format)."""
import sys

import numpy as np
import OpenImageIO as oiio


def read_rgb(path, who):
    """The image's first three channels as float64, height x width x 3; exits naming `who` and the file when
    it cannot be read."""
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        sys.exit(f"{who}: cannot read {path}: {oiio.geterror()}")
    px = inp.read_image(format="float")
    inp.close()
    if px is None:
        sys.exit(f"{who}: cannot read the pixels of {path}")
    return np.asarray(px)[:, :, :3].astype(np.float64)
