; B7 (problems/b7/scene.yaml, B1 with an OctoMap environment) uses this file unchanged: a copy of B1's.
; aSyMov fork-lift domain (Gravot, Cambon & Alami, §2.2): the geometric interface is the predicates
; compose / belongs-to / is-specific-pos / connection / on; goto, grasp and ungrasp are ordinary
; actions. The planner gives them geometric meaning through these predicates and the scene.
(define (domain asymov-forklifts)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types robot position roadmap-type pos-type)
  (:constants ti ta pl - roadmap-type)
  (:predicates
    (compose ?r1 ?r2 ?r3 - robot)
    (belongs-to ?p - position ?r - robot ?t - roadmap-type)
    (is-specific-pos ?p - position ?t - pos-type)
    (connection ?p1 ?p2 - position)
    (on ?r - robot ?p - position))

  ; A motion in one roadmap (transit TI or transfer TA): a general_motion link.
  (:action goto
    :parameters (?r - robot ?p1 ?p2 - position ?t - roadmap-type)
    :precondition (and (on ?r ?p1) (belongs-to ?p1 ?r ?t) (belongs-to ?p2 ?r ?t)
                       (not (= ?p1 ?p2)) (not (= ?t pl)))
    :effect (and (not (on ?r ?p1)) (on ?r ?p2)))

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
