"""The cached decks a mission simulation needs, as independent builds (issue 16).

On a fresh machine the first evaluations of a study build the rotor performance decks (free air and
in ground effect), the engine deck and the noise hemisphere database (:mod:`.deck_cache`); left to the
workers, every worker builds every deck at once. :func:`mission_deck_builds` lists those not yet in
the cache as :class:`simulators.adapter.DeckBuild` s, which the pipeline shares out over its workers
(one deck per worker, the longest first) before the first evaluation; the workers' ``setup`` then
loads them. Each build goes through the same entry point as a simulation (``PowerModel.deck``,
``Powerplant``, :func:`.noise.mission_noise.hemisphere_database`), so it builds exactly the deck a
simulation would.
"""

from __future__ import annotations

from simulators.adapter import DeckBuild
from simulators.rotorcraft.deck_cache import cache_misses


def rotor_free_air(aircraft) -> None:
    """The out-of-ground-effect rotor deck of ``aircraft`` (built or loaded)."""
    from simulators.rotorcraft.performance import PowerModel

    _ = PowerModel(aircraft, decks=True).deck


def rotor_ground(aircraft) -> None:
    """The in-ground-effect rotor deck of ``aircraft`` (built or loaded; not the free-air one)."""
    from simulators.rotorcraft.rotor.level1.rotor_deck import RotorDeck

    RotorDeck.ground_table(aircraft)


def engine(engine_definition, n_engines: int) -> None:
    """The engine deck (built or loaded)."""
    from simulators.rotorcraft.engine import Powerplant

    _ = Powerplant(engine_definition, n_engines, decks=True).solver


def noise_database(aircraft, settings) -> None:
    """The hemisphere database of the noise settings' source (built or loaded)."""
    from simulators.rotorcraft.noise.mission_noise import hemisphere_database

    hemisphere_database(aircraft, settings)


def mission_deck_builds(aircraft, engine_definition, noise_settings) -> list[DeckBuild]:
    """The builds of the decks a mission of ``aircraft`` needs that the cache misses, the longest
    first (CPU seconds measured on the police study, docs/search.md#where-the-time-goes: noise
    database, engine deck, free-air rotor deck, ground deck)."""
    builds = []
    if noise_settings is not None and noise_settings.source.hemispheres is None:
        builds.append(DeckBuild("noise hemisphere database", noise_database, (aircraft, noise_settings)))
    builds.append(DeckBuild("engine deck", engine, (engine_definition, aircraft.n_engines)))
    builds.append(DeckBuild("rotor deck (free air)", rotor_free_air, (aircraft,)))
    builds.append(DeckBuild("rotor deck (ground effect)", rotor_ground, (aircraft,)))
    missing = cache_misses([b.function for b in builds], [b.args for b in builds])
    return [b for b, miss in zip(builds, missing, strict=True) if miss]
