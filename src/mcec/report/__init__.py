"""Figures, tables and the HTML report, built from run and sweep folders alone.

    from mcec.report import build_report
    build_report("runs/reproduce/smoke")          # -> runs/reproduce/smoke/report/report.html
"""

from mcec.report.build import build_report
from mcec.report.tables import PAPER_TABLE2, TABLE2_METRICS

__all__ = ["PAPER_TABLE2", "TABLE2_METRICS", "build_report"]
