# Local default profile (picked up automatically from the repository root).
cores: 2                     # the 2-core reference machine; override with -j / --cores
printshellcmds: true
rerun-incomplete: true       # after a kill, redo the jobs that did not finish
keep-going: false
latency-wait: 5
show-failed-logs: true
