; B8 — B1's fork-lift domain with batteries (numeric fluents, PDDL 2.1 level 2, as the paper's
; Metric-FF base has them): every motion uses one unit of the driving fork-lift's battery, and a
; purely symbolic `recharge` fills it at a charging station. The geometric interface is B1's
; (Gravot, Cambon & Alami, §2.2): compose / belongs-to / is-specific-pos / connection / on, with
; goto, grasp and ungrasp as ordinary actions.
(define (domain asymov-forklifts-battery)
  (:requirements :strips :typing :negative-preconditions :equality :numeric-fluents)
  (:types robot position roadmap-type pos-type)
  (:constants ti ta pl - roadmap-type)
  (:predicates
    (compose ?r1 ?r2 ?r3 - robot)
    (belongs-to ?p - position ?r - robot ?t - roadmap-type)
    (is-specific-pos ?p - position ?t - pos-type)
    (connection ?p1 ?p2 - position)
    (on ?r - robot ?p - position)
    (drives ?r ?b - robot)         ; ?b's battery moves ?r (a fork-lift alone or carrying)
    (charger ?p - position))
  (:functions (charge ?b - robot) (capacity ?b - robot) (recharges))

  ; A motion in one roadmap (transit TI or transfer TA): a general_motion link.
  ; Each motion uses one unit of the fork-lift's battery.
  (:action goto
    :parameters (?r - robot ?p1 ?p2 - position ?t - roadmap-type ?b - robot)
    :precondition (and (on ?r ?p1) (belongs-to ?p1 ?r ?t) (belongs-to ?p2 ?r ?t)
                       (not (= ?p1 ?p2)) (not (= ?t pl)) (drives ?r ?b) (>= (charge ?b) 1))
    :effect (and (not (on ?r ?p1)) (on ?r ?p2) (decrease (charge ?b) 1)))

  ; A purely symbolic action: a fork-lift alone at a charging station fills its battery.
  (:action recharge
    :parameters (?r - robot ?p - position)
    :precondition (and (on ?r ?p) (charger ?p) (drives ?r ?r) (< (charge ?r) (capacity ?r)))
    :effect (and (assign (charge ?r) (capacity ?r)) (increase (recharges) 1)))

  ; Robot composition: ?r takes ?o and becomes ?newr (a roadmap_switch link TI -> TA).
  (:action grasp
    :parameters (?r ?o ?newr - robot ?p1 ?p2 ?p3 - position)
    :precondition (and (on ?r ?p1) (on ?o ?p2) (compose ?r ?o ?newr)
                       (connection ?p1 ?p3) (connection ?p2 ?p3))
    :effect (and (not (on ?r ?p1)) (not (on ?o ?p2)) (on ?newr ?p3)))

  ; Decomposition: ?newr puts ?o down and becomes ?r again (a roadmap_switch link TA -> TI).
  (:action ungrasp
    :parameters (?r ?o ?newr - robot ?p1 ?p2 ?p3 - position)
    :precondition (and (on ?newr ?p1) (compose ?r ?o ?newr)
                       (connection ?p1 ?p2) (connection ?p1 ?p3)
                       (belongs-to ?p2 ?o pl) (belongs-to ?p3 ?r ti))
    :effect (and (not (on ?newr ?p1)) (on ?o ?p2) (on ?r ?p3))))
