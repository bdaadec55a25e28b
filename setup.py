"""Build of the scoursph package: the cffi extension compiles the C core in core/."""
from setuptools import setup

setup(cffi_modules=["python/scoursph/_build.py:ffibuilder"])
