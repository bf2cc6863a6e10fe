; A gripper domain with deliberate errors (undefined predicate, wrong arity) for the CLI test.
(define (domain gripper-strips)
  (:requirements :strips)
  (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g) (carry ?o ?g))
  (:action move
    :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (at-robby ?from ?to))
    :effect (and (at-robbie ?to) (not (at-robby ?from)))))
