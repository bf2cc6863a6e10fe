; Test fixture: one room, fork-lifts that carry boxes, and a door that a switch opens.
(define (domain room)
  (:requirements :strips :typing)
  (:types robot box position door)
  (:predicates (at ?r - robot ?p - position)
               (box-at ?b - box ?p - position)
               (holding ?r - robot ?b - box)
               (free ?r - robot)
               (reach ?rp - position ?bp - position)
               (door-switch ?d - door ?p - position)
               (door-open ?d - door))
  (:action goto
    :parameters (?r - robot ?from - position ?to - position)
    :precondition (at ?r ?from)
    :effect (and (not (at ?r ?from)) (at ?r ?to)))
  (:action grasp
    :parameters (?r - robot ?b - box ?rp - position ?bp - position)
    :precondition (and (at ?r ?rp) (free ?r) (box-at ?b ?bp) (reach ?rp ?bp))
    :effect (and (holding ?r ?b) (not (free ?r)) (not (box-at ?b ?bp))))
  (:action ungrasp
    :parameters (?r - robot ?b - box ?rp - position ?bp - position)
    :precondition (and (at ?r ?rp) (holding ?r ?b) (reach ?rp ?bp))
    :effect (and (box-at ?b ?bp) (free ?r) (not (holding ?r ?b))))
  (:action open-door
    :parameters (?r - robot ?d - door ?p - position)
    :precondition (and (at ?r ?p) (door-switch ?d ?p))
    :effect (door-open ?d)))
