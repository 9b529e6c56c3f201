"""Colour images from sensor_msgs/Image: every encoding the detector takes gives what
cv_bridge gives, padded rows are read by their step, and what cannot be a colour image
is refused with the reason."""
import numpy as np
import pytest

pytest.importorskip("rospy")
cv_bridge = pytest.importorskip("cv_bridge")
from sensor_msgs.msg import Image  # noqa: E402

from pointing_gesture.ros.conversions import (  # noqa: E402
    COLOUR_ENCODINGS, InputError, UNNAMED_COLOUR, bgr_from_msg)

BRIDGE = cv_bridge.CvBridge()
HEIGHT, WIDTH = 24, 38


def pixels(encoding, seed=1):
    dtype, channels = BRIDGE.encoding_to_dtype_with_channels(encoding)
    rng = np.random.default_rng(seed)
    high = 65536 if dtype == "uint16" else 256
    shape = (HEIGHT, WIDTH) if channels == 1 else (HEIGHT, WIDTH, channels)
    return rng.integers(0, high, shape).astype(dtype)


def padded(msg, extra=6):
    """The same image with `extra` junk bytes at the end of every row."""
    rows = np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.step)
    junk = np.full((msg.height, extra), 77, np.uint8)
    out = Image(height=msg.height, width=msg.width, encoding=msg.encoding,
                is_bigendian=msg.is_bigendian, step=msg.step + extra)
    out.data = np.hstack((rows, junk)).tobytes()
    return out


def known_to_cv_bridge(encoding):
    try:
        BRIDGE.encoding_to_dtype_with_channels(encoding)
    except (cv_bridge.CvBridgeError, TypeError, ValueError, AttributeError):
        return False
    return True


NAMED = [e for e in COLOUR_ENCODINGS if e not in UNNAMED_COLOUR]
# Noetic's cv_bridge knows yuv422_yuy2, Debian's does not: its own test below covers it.
BRIDGED = [e for e in NAMED if known_to_cv_bridge(e)]


def test_every_named_encoding_is_compared_with_cv_bridge_or_on_its_own():
    assert set(NAMED) - set(BRIDGED) <= {"yuv422_yuy2"}
    assert len(BRIDGED) >= 15


@pytest.mark.parametrize("encoding", BRIDGED)
def test_each_colour_encoding_reads_as_cv_bridge_reads_it(encoding):
    msg = BRIDGE.cv2_to_imgmsg(pixels(encoding), encoding)
    expected = BRIDGE.imgmsg_to_cv2(msg, "bgr8")
    image = bgr_from_msg(msg)
    assert image.dtype == np.uint8 and image.shape == (HEIGHT, WIDTH, 3)
    assert image.flags["C_CONTIGUOUS"]
    np.testing.assert_array_equal(image, expected)
    np.testing.assert_array_equal(bgr_from_msg(padded(msg)), expected)


def test_yuyv_is_read_in_its_own_byte_order():
    """Noetic's yuv422_yuy2 (YUYV) is yuv422 (UYVY) with each byte pair swapped."""
    uyvy = BRIDGE.cv2_to_imgmsg(pixels("yuv422"), "yuv422")
    yuyv = Image(height=uyvy.height, width=uyvy.width, encoding="yuv422_yuy2",
                 step=uyvy.step)
    yuyv.data = np.frombuffer(uyvy.data, np.uint8).reshape(-1, 2)[:, ::-1].tobytes()
    np.testing.assert_array_equal(bgr_from_msg(yuyv), bgr_from_msg(uyvy))


def test_big_endian_16_bit_images_are_swapped():
    little = BRIDGE.cv2_to_imgmsg(pixels("rgb16"), "rgb16")
    big = Image(height=little.height, width=little.width, encoding="rgb16",
                is_bigendian=1, step=little.step)
    big.data = np.frombuffer(little.data, "<u2").astype(">u2").tobytes()
    np.testing.assert_array_equal(bgr_from_msg(big), bgr_from_msg(little))


@pytest.mark.parametrize("unnamed, named", sorted(UNNAMED_COLOUR.items()))
def test_type_only_encodings_are_read_in_opencv_order(unnamed, named):
    """What cv2_to_imgmsg(frame) publishes when given no encoding (8UC3 for a BGR
    frame): read as OpenCV's own order, which cv_bridge's bgr8 conversion refuses."""
    frame = pixels(named)
    msg = BRIDGE.cv2_to_imgmsg(frame)
    assert msg.encoding == unnamed
    np.testing.assert_array_equal(bgr_from_msg(msg),
                                  bgr_from_msg(BRIDGE.cv2_to_imgmsg(frame, named)))


@pytest.mark.parametrize("encoding, size, cut, reason", [
    ("16UC1", (HEIGHT, WIDTH), 0, "depth encoding"),
    ("32FC1", (HEIGHT, WIDTH), 0, "depth encoding"),
    ("bogus", (HEIGHT, WIDTH), 0, "not supported"),
    ("", (HEIGHT, WIDTH), 0, "not supported"),
    ("bgr8", (4, 4), 0, "tiny"),
    ("bgr8", (HEIGHT, WIDTH), 1, "truncated"),
])
def test_what_cannot_be_a_colour_image_is_refused_with_why(encoding, size, cut, reason):
    height, width = size
    msg = Image(height=height, width=width, encoding=encoding, step=width * 3)
    msg.data = bytes(max(0, msg.step * height - cut))
    with pytest.raises(InputError, match=reason):
        bgr_from_msg(msg)


def test_a_step_shorter_than_a_row_is_refused():
    msg = BRIDGE.cv2_to_imgmsg(pixels("bgr8"), "bgr8")
    msg.step -= 3
    with pytest.raises(InputError, match="truncated"):
        bgr_from_msg(msg)
