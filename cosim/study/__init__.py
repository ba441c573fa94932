"""Safety studies: a study file (base scenario x factors x axes) -> episodes -> results.parquet and a report.

Layout: `spec` (the study file, validated with file + key errors; episodes and their stable ids), `samplers` (grid,
random, sobol, cross_entropy: a registry), `episode` (one `cosim run`-equivalent call that knows nothing of the
study), `executors` (a local process pool and Ray behind one interface), `runner` (resume, retries, progress, the
cross-entropy loop), `results` (the results table), `stats` (Clopper-Pearson and episode-clustered intervals),
`report` (summary.json, report.md and its figures), `suite` (`cosim regress`), `compare` (`cosim compare`: two runs of
one design, or two controllers of one study, paired episode by episode).
"""

STUDY_FILE = "study.json"
"""The study folder's marker: the study's name and fingerprint (`runner`). Here, not in `runner`, so that
`cosim study` can tell a fresh folder before it imports anything heavier."""
