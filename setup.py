# Do not run directly: catkin_python_setup() in CMakeLists.txt uses this.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup_args = generate_distutils_setup(
    packages=["pointing_gesture", "pointing_gesture.ros", "pointing_gesture.ros.sim",
              "pointing_gesture.sim", "pointing_gesture.detection"],
    package_dir={"": "src"},
)

setup(**setup_args)
