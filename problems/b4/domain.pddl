; Domain skeleton written by `asymov init` for b4/scene.yaml.
(define (domain asymov-generated)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types robot position roadmap-type pos-type)
  (:constants ti ta pl - roadmap-type init bay1-back bay2-back blue-spot red-spot - pos-type)
  (:predicates
    (compose ?r1 ?r2 ?r3 - robot)
    (belongs-to ?p - position ?r - robot ?t - roadmap-type)
    (is-specific-pos ?p - position ?t - pos-type)
    (connection ?p1 ?p2 - position)
    (on ?r - robot ?p - position))

  (:action goto
    :parameters (?r - robot ?p1 ?p2 - position ?t - roadmap-type)
    :precondition (and (on ?r ?p1) (belongs-to ?p1 ?r ?t) (belongs-to ?p2 ?r ?t)
                       (not (= ?p1 ?p2)) (not (= ?t pl)))
    :effect (and (not (on ?r ?p1)) (on ?r ?p2)))

  (:action grasp
    :parameters (?r ?o ?newr - robot ?p1 ?p2 ?p3 - position)
    :precondition (and (on ?r ?p1) (on ?o ?p2) (compose ?r ?o ?newr)
                       (connection ?p1 ?p3) (connection ?p2 ?p3))
    :effect (and (not (on ?r ?p1)) (not (on ?o ?p2)) (on ?newr ?p3)))

  (:action ungrasp
    :parameters (?r ?o ?newr - robot ?p1 ?p2 ?p3 - position)
    :precondition (and (on ?newr ?p1) (compose ?r ?o ?newr)
                       (connection ?p1 ?p2) (connection ?p1 ?p3)
                       (belongs-to ?p2 ?o pl) (belongs-to ?p3 ?r ti))
    :effect (and (not (on ?newr ?p1)) (on ?o ?p2) (on ?r ?p3)))

  ; Add purely symbolic actions here, e.g. an open-door needing (have-magnetic-key ?r) and a robot
  ; at a position (is-specific-pos ?p door_area).
)
