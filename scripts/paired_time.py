#!/usr/bin/env python3
"""Paired whole-process timing of two commands: gearwearpy.paired_time. Usage: see --help."""

import os
import sys

# this checkout's package first (also when another checkout's is installed in the venv)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from gearwearpy.paired_time import main

if __name__ == "__main__":
    sys.exit(main())
