"""Stable short hashes of config fragments: what provenance, run identities and restart keys
are taken of (canonical JSON, so that key order never changes a hash)."""

from __future__ import annotations

import hashlib
import json
from typing import Any


def config_hash(*parts: Any) -> str:
    """Short stable hash of config fragments (canonical JSON), for provenance attributes."""
    text = json.dumps(parts, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]
