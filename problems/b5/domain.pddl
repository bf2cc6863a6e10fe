; B5 — locked door: the aSyMov fork-lift domain plus purely symbolic actions (§2.2): a robot at the
; key station takes the magnetic key; with the key, in the door area, it opens the door. The door
; panel is a scene obstacle that exists while (door-open d1) is false.
(define (domain asymov-locked-door)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types robot position roadmap-type pos-type door)
  (:constants ti ta pl - roadmap-type key_station door_area - pos-type)
  (:predicates
    (compose ?r1 ?r2 ?r3 - robot)
    (belongs-to ?p - position ?r - robot ?t - roadmap-type)
    (is-specific-pos ?p - position ?t - pos-type)
    (connection ?p1 ?p2 - position)
    (on ?r - robot ?p - position)
    (have-magnetic-key ?r - robot)
    (door-open ?d - door))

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

  ; Purely symbolic actions: no geometric effect, but they need the robot in a specific area.
  (:action take-key
    :parameters (?r - robot ?p - position)
    :precondition (and (on ?r ?p) (is-specific-pos ?p key_station))
    :effect (have-magnetic-key ?r))

  (:action open-door
    :parameters (?r - robot ?p - position ?d - door)
    :precondition (and (on ?r ?p) (is-specific-pos ?p door_area) (have-magnetic-key ?r))
    :effect (door-open ?d)))
