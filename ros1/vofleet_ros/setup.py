# catkin_python_setup() installs the vofleet_ros Python package from src/ (do not run directly).
from setuptools import setup

from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["vofleet_ros"], package_dir={"": "src"}))
