; Gripper with a ball that starts in no room: its goal is unreachable (exit code 10).
(define (problem gripper-unsolvable)
   (:domain gripper-strips)
   (:objects rooma roomb ball1 ball2 left right)
   (:init (room rooma) (room roomb) (ball ball1) (ball ball2) (at-robby rooma)
          (free left) (free right) (at ball1 rooma) (gripper left) (gripper right))
   (:goal (and (at ball1 roomb) (at ball2 roomb))))
