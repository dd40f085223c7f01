"""Cells of a map (every axis but the magnitude) and runs (a cell at one magnitude), with their keys."""
import math
from dataclasses import dataclass


def canonical(x):
    """The text of a number in keys and rows: rounded to 1e-9 so that a value read back is the same key."""
    return repr(round(float(x), 9))


@dataclass(frozen=True)
class Cell:
    variant: str
    engine: str
    body: str
    direction_deg: float
    pulse_s: float
    phase_index: int
    push_time_s: float

    def key(self):
        return (self.variant, self.engine, self.body, canonical(self.direction_deg), canonical(self.pulse_s),
                str(self.phase_index))

    def impulse(self, magnitude):
        """World-frame impulse vector [N·s] of the given magnitude in this cell's horizontal direction."""
        a = math.radians(self.direction_deg)
        return (round(magnitude * math.cos(a), 9), round(magnitude * math.sin(a), 9), 0.0)


@dataclass(frozen=True)
class Run:
    cell: Cell
    magnitude_Ns: float

    def key(self):
        return self.cell.key() + (canonical(self.magnitude_Ns),)

    def folder_name(self):
        c = self.cell
        return (f"{c.variant}_{c.engine}_{c.body}_d{canonical(c.direction_deg)}_p{canonical(c.pulse_s)}"
                f"_ph{c.phase_index:02d}_j{canonical(self.magnitude_Ns)}")


def expand_cells(spec):
    """Every combination of the axes, in a fixed order (the order of runs.csv for a grid)."""
    cells = []
    for variant in spec.variants:
        for engine in spec.engines:
            for body in spec.bodies:
                for pulse in spec.pulses_s:
                    for direction in spec.directions_deg:
                        for i in range(spec.phases.count):
                            cells.append(Cell(variant.name, engine, body, float(direction), float(pulse), i,
                                              spec.phases.time(i)))
    return cells
