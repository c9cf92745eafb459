"""Scan2BIM: turn a laser scan of an existing building into a BIM hand-off.

The library logs through the ``scan2bim`` logger and never prints; the command
line (:mod:`scan2bim.cli`) is the only place that reports to the user.
"""
import logging

__version__ = "0.1.0"
SCHEMA_VERSION = "1.1"

logging.getLogger(__name__).addHandler(logging.NullHandler())
