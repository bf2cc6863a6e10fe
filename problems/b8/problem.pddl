; B8 — B1's relay (two rooms, the paper's Fig. 2; the same scene) with batteries: F1 and F2 start
; with 2 units of 4, one per motion; B1's plan drives F2 four times, so a plan either recharges F2
; at the charging station in room A (p_ta_ti_fb_f2) or lets F1 drive more. Metric: fewest recharges.
(define (problem b8-battery-relay)
  (:domain asymov-forklifts-battery)
  (:objects
    f1 f2 fb bb f1-fb f2-fb f2-bb - robot
    p_init_f1 p_init_f2 p_ti_ta_fb_f1 p_ta_ti_fb_f1 p_ti_ta_fb_f2 p_ta_ti_fb_f2
    p_ti_ta_bb_f2 p_ta_ti_bb_f2
    p_ti_ta_f1-fb p_ta_ti_f1-fb p_ta_ti_f1-fb_goal
    p_ti_ta_f2-fb p_ta_ti_f2-fb p_ta_ti_f2-fb_goal
    p_ti_ta_f2-bb p_ta_ti_f2-bb
    p_init_fb p_placed_fb p_goal_fb p_init_bb p_placed_bb - position
    init goal - pos-type)
  (:init
    (compose f1 fb f1-fb) (compose f2 fb f2-fb) (compose f2 bb f2-bb)
    ; transit positions of the robots alone
    (belongs-to p_init_f1 f1 ti) (belongs-to p_ti_ta_fb_f1 f1 ti) (belongs-to p_ta_ti_fb_f1 f1 ti)
    (belongs-to p_init_f2 f2 ti) (belongs-to p_ti_ta_fb_f2 f2 ti) (belongs-to p_ta_ti_fb_f2 f2 ti)
    (belongs-to p_ti_ta_bb_f2 f2 ti) (belongs-to p_ta_ti_bb_f2 f2 ti)
    ; transfer positions of the composed robots
    (belongs-to p_ti_ta_f1-fb f1-fb ta) (belongs-to p_ta_ti_f1-fb f1-fb ta) (belongs-to p_ta_ti_f1-fb_goal f1-fb ta)
    (belongs-to p_ti_ta_f2-fb f2-fb ta) (belongs-to p_ta_ti_f2-fb f2-fb ta) (belongs-to p_ta_ti_f2-fb_goal f2-fb ta)
    (belongs-to p_ti_ta_f2-bb f2-bb ta) (belongs-to p_ta_ti_f2-bb f2-bb ta)
    ; placements of the objects
    (belongs-to p_init_fb fb pl) (belongs-to p_placed_fb fb pl) (belongs-to p_goal_fb fb pl)
    (belongs-to p_init_bb bb pl) (belongs-to p_placed_bb bb pl)
    ; grasp: robot position + object position -> composed position
    (connection p_ti_ta_fb_f1 p_ti_ta_f1-fb) (connection p_init_fb p_ti_ta_f1-fb)
    (connection p_placed_fb p_ti_ta_f1-fb) (connection p_goal_fb p_ti_ta_f1-fb)
    (connection p_ti_ta_fb_f2 p_ti_ta_f2-fb) (connection p_init_fb p_ti_ta_f2-fb)
    (connection p_placed_fb p_ti_ta_f2-fb) (connection p_goal_fb p_ti_ta_f2-fb)
    (connection p_ti_ta_bb_f2 p_ti_ta_f2-bb) (connection p_init_bb p_ti_ta_f2-bb)
    (connection p_placed_bb p_ti_ta_f2-bb)
    ; ungrasp: composed position -> object position + robot position
    (connection p_ta_ti_f1-fb p_placed_fb) (connection p_ta_ti_f1-fb p_ta_ti_fb_f1)
    (connection p_ta_ti_f1-fb_goal p_goal_fb) (connection p_ta_ti_f1-fb_goal p_ta_ti_fb_f1)
    (connection p_ta_ti_f2-fb p_placed_fb) (connection p_ta_ti_f2-fb p_ta_ti_fb_f2)
    (connection p_ta_ti_f2-fb_goal p_goal_fb) (connection p_ta_ti_f2-fb_goal p_ta_ti_fb_f2)
    (connection p_ta_ti_f2-bb p_placed_bb) (connection p_ta_ti_f2-bb p_ta_ti_bb_f2)
    ; specific positions: initial configurations and the goal region
    (is-specific-pos p_init_f1 init) (is-specific-pos p_init_f2 init)
    (is-specific-pos p_init_fb init) (is-specific-pos p_init_bb init)
    (is-specific-pos p_goal_fb goal) (is-specific-pos p_ta_ti_f1-fb_goal goal)
    (is-specific-pos p_ta_ti_f2-fb_goal goal)
    ; where everything is
    (on f1 p_init_f1) (on f2 p_init_f2) (on fb p_init_fb) (on bb p_init_bb)
    ; batteries: one unit per motion; F2 needs more than it has, the charger is in room A
    (drives f1 f1) (drives f1-fb f1) (drives f2 f2) (drives f2-fb f2) (drives f2-bb f2)
    (= (charge f1) 2) (= (capacity f1) 4) (= (charge f2) 2) (= (capacity f2) 4) (= (recharges) 0)
    (charger p_ta_ti_fb_f2))
  (:goal (on fb p_goal_fb))
  (:metric minimize (recharges)))
