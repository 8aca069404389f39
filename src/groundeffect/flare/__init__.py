"""Flare control: flare laws (one protocol; the paper's Eq. 11 law is FlareLaw), closed loop (Eq. B4, Table B2), root loci vs height and gain."""

from groundeffect.flare.closed_loop import (ClosedLoopModel, build_closed_loop,
                                            closed_loop_polynomial, height_stabilising_gain)
from groundeffect.flare.law import FeedbackGains, FlareControlLaw, FlareLaw, FlareState
from groundeffect.flare.root_locus import (RootLocus, Threshold, P_unstable_below_z,
                                           closed_loop_modes, root_locus_gain, root_locus_height)

__all__ = [
    "ClosedLoopModel", "FeedbackGains", "FlareControlLaw", "FlareLaw", "FlareState", "build_closed_loop", "closed_loop_polynomial",
    "height_stabilising_gain", "RootLocus", "Threshold", "P_unstable_below_z",
    "closed_loop_modes", "root_locus_gain", "root_locus_height",
]
