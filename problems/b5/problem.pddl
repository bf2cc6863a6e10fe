; B5 — locked door: one fork-lift F1 must bring box1 from room A into the goal area of room B; the
; door d1 between the rooms is closed until a robot holding the magnetic key opens it.
(define (problem b5-locked-door)
  (:domain asymov-locked-door)
  (:objects
    f1 box1 f1-box1 - robot
    p_init_f1 p_ti_ta_box1_f1 p_ta_ti_box1_f1 p_key_f1 p_door_f1
    p_ti_ta_f1-box1 p_ta_ti_f1-box1 p_ta_ti_f1-box1_goal
    p_init_box1 p_placed_box1 p_goal_box1 - position
    init goal - pos-type
    d1 - door)
  (:init
    (compose f1 box1 f1-box1)
    (belongs-to p_init_f1 f1 ti) (belongs-to p_ti_ta_box1_f1 f1 ti) (belongs-to p_ta_ti_box1_f1 f1 ti)
    (belongs-to p_key_f1 f1 ti) (belongs-to p_door_f1 f1 ti)
    (belongs-to p_ti_ta_f1-box1 f1-box1 ta) (belongs-to p_ta_ti_f1-box1 f1-box1 ta)
    (belongs-to p_ta_ti_f1-box1_goal f1-box1 ta)
    (belongs-to p_init_box1 box1 pl) (belongs-to p_placed_box1 box1 pl) (belongs-to p_goal_box1 box1 pl)
    (connection p_ti_ta_box1_f1 p_ti_ta_f1-box1) (connection p_init_box1 p_ti_ta_f1-box1)
    (connection p_placed_box1 p_ti_ta_f1-box1) (connection p_goal_box1 p_ti_ta_f1-box1)
    (connection p_ta_ti_f1-box1 p_placed_box1) (connection p_ta_ti_f1-box1 p_ta_ti_box1_f1)
    (connection p_ta_ti_f1-box1_goal p_goal_box1) (connection p_ta_ti_f1-box1_goal p_ta_ti_box1_f1)
    (is-specific-pos p_init_f1 init) (is-specific-pos p_init_box1 init)
    (is-specific-pos p_key_f1 key_station) (is-specific-pos p_door_f1 door_area)
    (is-specific-pos p_goal_box1 goal) (is-specific-pos p_ta_ti_f1-box1_goal goal)
    (on f1 p_init_f1) (on box1 p_init_box1))
  (:goal (on box1 p_goal_box1)))
