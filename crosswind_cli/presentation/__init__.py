"""Presentation: what cw shows people (tables, one-run summaries, display units). Compute code
never imports it; it reads results (the typed run result, a sweep's outcome, a results file)
and turns them into text. The figures are :mod:`crosswind_cli.plot`, the same layer."""
