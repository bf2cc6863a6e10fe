# A plan request (topic /asymov/plan_request). Contents of the three input files travel in the
# message; the file names are used in diagnostics. Answered on /asymov/plan_result by a PlanResult
# with the same correlation_id (progress on /asymov/plan_progress).
string correlation_id
string scene_yaml
string scene_file_name
string domain_pddl
string domain_file_name
string problem_pddl
string problem_file_name
# Random seed of the roadmaps (0 = the planner's default).
uint64 seed
# Seconds for the search (<= 0 = the planner's default, 60).
float64 time_limit
