"""Colour images from sensor_msgs/CompressedImage (image_transport's `compressed`):
JPEG and PNG of colour and grey images decode to BGR, and what cannot be a colour
image is refused with the reason."""
import cv2
import numpy as np
import pytest

pytest.importorskip("rospy")
from sensor_msgs.msg import CompressedImage  # noqa: E402

from pointing_gesture.ros.conversions import InputError, bgr_from_compressed  # noqa: E402


def compressed(image, ext=".jpg", fmt="bgr8; jpeg compressed bgr8"):
    ok, data = cv2.imencode(ext, image)
    assert ok
    return CompressedImage(format=fmt, data=data.tobytes())


def picture():
    """Smooth colour gradients, which JPEG keeps within a few grey levels."""
    y, x = np.mgrid[0:48, 0:64]
    return np.dstack([x * 4, y * 5, 255 - x * 2]).astype(np.uint8)


def test_jpeg_decodes_to_the_bgr_image_it_was_made_of():
    image = bgr_from_compressed(compressed(picture()))
    assert image.shape == (48, 64, 3) and image.dtype == np.uint8
    assert image.flags["C_CONTIGUOUS"]
    assert np.abs(image.astype(int) - picture()).mean() < 3.0
    # Blue stays blue: the channel order is BGR whatever the original encoding said.
    assert image[:, -1, 0].mean() > 200 and image[:, -1, 2].mean() < 160


def test_png_is_exact_and_grey_and_16_bit_images_come_out_as_8_bit_bgr():
    assert np.array_equal(bgr_from_compressed(compressed(picture(), ".png", "bgr8; png "
                                                         "compressed bgr8")), picture())
    grey = picture()[:, :, 1]
    out = bgr_from_compressed(compressed(grey, ".png", "mono8; png compressed mono8"))
    assert out.shape == (48, 64, 3) and np.array_equal(out[:, :, 0], grey)
    deep = (picture().astype(np.uint16) * 257)
    out = bgr_from_compressed(compressed(deep, ".png", "bgr16; png compressed bgr16"))
    assert out.dtype == np.uint8 and np.abs(out.astype(int) - picture()).max() <= 1


@pytest.mark.parametrize("msg, reason", [
    (CompressedImage(format="jpeg", data=b"not an image"), "could not be decoded"),
    (CompressedImage(format="jpeg", data=b""), "could not be decoded"),
    (CompressedImage(format="16UC1; compressedDepth png", data=b"\x00" * 12 + b"png"),
     "depth image"),
])
def test_what_cannot_be_decoded_as_colour_is_refused_with_why(msg, reason):
    with pytest.raises(InputError, match=reason):
        bgr_from_compressed(msg)


def test_a_tiny_image_is_refused():
    with pytest.raises(InputError, match="tiny"):
        bgr_from_compressed(compressed(np.zeros((8, 8, 3), np.uint8)))
