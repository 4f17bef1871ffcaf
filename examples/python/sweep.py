"""A sweep over a parameter of a Python rule, with a table of results.

For each step fraction f, the game of NearestLine (nearest_line.py) with
three robots on the line, from every robot at one point, searched up to a
state limit: the verdict, the states and whether the search was complete.

    PYTHONPATH=<build>/python python3 sweep.py [--max-states N]
"""

import argparse
import os

import ascat

HERE = os.path.dirname(os.path.abspath(__file__))
RULE = "python:%s:NearestLine" % os.path.join(HERE, "nearest_line.py")
FRACTIONS = ["1/4", "1/3", "1/2", "2/3", "1"]


def sweep(max_states=20000, fractions=FRACTIONS):
    rows = []
    for f in fractions:
        r = ascat.search(algorithm=RULE, param={"fraction": f}, dimension=1, robots=3,
                         max_states=max_states, quiet=True, threads=1)
        rows.append((f, r["verdict"], r["states"], r["complete"]))
    return rows


def table(rows):
    lines = ["| fraction | verdict | states | complete |", "|---|---|---|---|"]
    lines += ["| %s | %s | %d | %s |" % (f, v, s, "yes" if c else "no") for f, v, s, c in rows]
    return "\n".join(lines)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-states", type=int, default=20000)
    print(table(sweep(parser.parse_args().max_states)))
