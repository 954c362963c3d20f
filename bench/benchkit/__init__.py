"""bench/run's parts: measuring (measure), the machine and tools (machine,
prerequisites), one module per benchmark (suite_*), and what is written
from the figures (fit, plots, report)."""
