"""The coupled road vehicle-bridge-wind (RVBW) system (thesis chapter 6): the vehicle of part
1 and the bridge of part 3 iterated within every time step (6.7).

* :mod:`.kernel` - the jitted time loop (deck window, tyre forces on the modes, influence
  factors on the deck's wind loads, the iteration);
* :mod:`.crossing` - config -> arrays -> kernel -> a :class:`~crosswind_cli.coupling.crossing.CrossingRun`
  with the bridge's midspan histories.
"""

from .crossing import CouplingError, CrossingRun, deck_entry_times, lane_y, simulate_crossing

__all__ = ["CouplingError", "CrossingRun", "deck_entry_times", "lane_y", "simulate_crossing"]
