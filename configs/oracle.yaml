# Privileged upper bound: the simulator's geodesic OracleAgent (not an agent; sanity check).
oracle: true
