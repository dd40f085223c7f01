"""The push-recovery map: stride-sim runs over push direction, magnitude, phase, pulse, body, engine and
controller variants (docs/sweeps.md)."""
