# The answer to one PlanRequest (topic /asymov/plan_result), matched by correlation_id.
string correlation_id
# 0 solved, 10 symbolically unsolvable, 11 geometric validation failed, 20 time limit,
# 30 input error, 40 service unavailable, 50 internal error.
int32 exit_code
string status
# "file:line:col: message" lines of an input error.
string diagnostics
# The validated plan file (JSON, asymov docs/plan-format.md); empty when there is no plan.
string plan_json
# robot_names[i] follows paths[i]; frame "map", stamps are plan time.
string[] robot_names
nav_msgs/Path[] paths
