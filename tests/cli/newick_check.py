"""Reads `medea genealogy --newick` output with Biopython, as a user would, and checks that its
leaves are the final population: one leaf per extant genome, and no inner label taken for a
support value.

  newick_check.py TREE.nwk FINAL_POPULATION [--needs-inner-leaf]

--needs-inner-leaf: also require a living genome with living descendants (a zero-length leaf),
so that the case is exercised. Prints one line per failed check and exits 1 if any failed.
"""
import sys

from Bio import Phylo


def main(path, expected, *flags):
    trees = list(Phylo.parse(path, "newick"))
    leaves = [leaf.name for tree in trees for leaf in tree.get_terminals()]
    inner = [c for tree in trees for c in tree.get_nonterminals()]
    failures = []
    if len(leaves) != int(expected):
        failures.append(f"{len(leaves)} leaves, expected the final population's {expected}")
    if len(set(leaves)) != len(leaves):
        failures.append("a genome is a leaf twice")
    if any(c.confidence is not None for c in inner):
        failures.append("an inner label was read as a confidence")
    if any(c.name is None or not c.name.startswith("g") for c in inner):
        failures.append("an inner node lacks its g<genome> name")
    inner_leaves = [c for c in inner for k in c.clades
                    if k.is_terminal() and k.branch_length == 0 and "g" + k.name == c.name]
    if "--needs-inner-leaf" in flags and not inner_leaves:
        failures.append("no living genome with living descendants: the case is not exercised")
    for failure in failures:
        print(f"FAILED: {path}: {failure}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
