"""A vision rule on the line, written in Python: step toward or away from the
nearest other robot.

In its own frame (the robot at 0) a robot finds the nearest other occupied
locations N (one or two: one on each side).  For each q in N it moves to
f q with probability toward/|N| and to -f q with away/|N|, and otherwise
stays.  When every robot is on its location it moves to 1 or -1 with
(toward + away)/2 each.  This is the built-in `nearest` on the line.

    ascat search --algorithm python:nearest_line.py:NearestLine \\
        --param fraction=1/3 --dimension 1 --robots 3
"""

from fractions import Fraction
import math


class NearestLine:
    """toward / away from the nearest other location on the line, or stay"""

    dimension = 1
    vision = True           # view.occupied: every occupied location, local
    multiplicity = False
    parameters = {"fraction": "1/3", "toward": "1/2", "away": "1/2"}

    def __init__(self, fraction, toward, away):
        self.f, self.p, self.a = Fraction(fraction), Fraction(toward), Fraction(away)
        if self.f <= 0 or self.p < 0 or self.a < 0 or self.p + self.a > 1:
            raise ValueError("need fraction > 0, toward, away >= 0 and toward + away <= 1")

    def distribution(self, view):
        others = [x for (x, _) in view.occupied if x != 0]
        outcomes = []
        if not others:
            half = (self.p + self.a) / 2
            outcomes += [(half, (1, 0)), (half, (-1, 0))]
        else:
            d = min(abs(x) for x in others)
            nearest = sorted({x for x in others if abs(x) == d})
            for q in nearest:
                outcomes.append((self.p / len(nearest), (self.f * q, 0)))
                outcomes.append((self.a / len(nearest), (-self.f * q, 0)))
        outcomes.append((1 - self.p - self.a, (0, 0)))
        outcomes = [o for o in outcomes if o[0] > 0]
        coins = math.ceil(math.log2(len(outcomes))) if len(outcomes) > 1 else 0
        return [(p, dest, coins) for p, dest in outcomes]

    def frame_invariant(self, view):
        # Optional: True when, for this view, the answer in global
        # coordinates does not depend on the robot's frame; the search then
        # tries one frame instead of every one.  Here f q and -f q turn and
        # scale with q, and a tie on the line is split symmetrically; only
        # the unit moves of a robot that sees nobody else depend on the frame.
        return any(x != 0 for (x, _) in view.occupied) or self.p + self.a == 0
