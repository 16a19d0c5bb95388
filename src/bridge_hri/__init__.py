"""bridge-hri: change an assistive robot's trajectory by speaking to it (BRIDGE, HRI '26)."""

__version__ = "0.1.0"
