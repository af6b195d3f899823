"""ttql_pair: numpy MDPs in and verdicts out for ttql-certify (python/README.md).

write_pair(path, source=(P, R, gamma), target=(P, R, gamma), layout=..., ...) writes an exact
ttql-mdp-pair/1 file; read_summary(dir) reads what a ttql-certify output directory (pair, rates, audit or experiment run)
says.
"""

from ._summary import Interval, Summary, Verdict, read_summary
from ._write import NormalizedRow, PairFile, write_pair

__all__ = ["write_pair", "PairFile", "NormalizedRow", "read_summary", "Summary", "Verdict", "Interval"]
__version__ = "0.1.0"
