# Section 5.2's "approximately twenty" insertions, DB-25: twenty runs with the world's default
# start error ([0.6, 0.4, 0.3] mm, [0.3, -0.2, 0.5] deg); each seed draws another sensor noise
# and drift. The same as `smp run skills/dconnector_25pin.yaml --seed N` for N = 1..20.
sweep: twenty_insertions_25pin
skill: ../skills/dconnector_25pin.yaml
world: ../worlds/dconnector_25pin.yaml
trials: 20
seed: 1
max_time: 65 s
