"""Algorithm 1 with a periodic u sequence, written in Python: a blind rule.

A robot that is alone stays.  A robot that shares its location draws j with
probability 2^(r-j-1) / (2^r - 1) (a fair coin per step of a geometric draw,
read modulo the period r) and moves to u(j), in its own frame.  This is the
built-in `alg1 --u periodic:...`, so the two search the same game.

    ascat search --algorithm python:periodic_rule.py:PeriodicU \\
        --param u="1,0;-1/2,1;-1/2,-1" --robots 3
"""

from fractions import Fraction


def parse_points(text):
    """'1,0;-1/2,1' -> [(Fraction(1), Fraction(0)), (Fraction(-1, 2), Fraction(1))]"""
    points = []
    for part in text.split(";"):
        x, y = part.split(",")
        points.append((Fraction(x), Fraction(y)))
    return points


class PeriodicU:
    """Algorithm 1 with a periodic u, written in Python"""

    dimension = 2
    vision = False          # blind: the view holds the multiplicity bit only
    multiplicity = True     # weak local multiplicity: view.others_here
    parameters = {"u": "1,0;-1/2,1;-1/2,-1"}

    def __init__(self, u):
        self.u = parse_points(u)
        if len(set(self.u)) != len(self.u):
            raise ValueError("the values of u must be distinct")

    def distribution(self, view):
        if not view.others_here:
            return [(Fraction(1), (0, 0))]
        r = len(self.u)
        total = 2 ** r - 1
        extra = Fraction(r, total)
        return [(Fraction(2 ** (r - j - 1), total), u, j + 1 + extra) for j, u in enumerate(self.u)]
