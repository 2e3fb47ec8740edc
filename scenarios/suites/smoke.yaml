# Three short (<= 15 s) arterial scenarios: a quick end-to-end check of the loop.
name: smoke
scenarios: [../smoke/*.yaml]
seeds: [0]
