# Progress of a running request (topic /asymov/plan_progress).
string correlation_id
# Seconds since the request was accepted.
float64 seconds
uint64 expansions
uint64 roadmap_nodes
string text
