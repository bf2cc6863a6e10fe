; Test fixture: r1 takes fb from b_init to b_goal; r2 is parked; d1 can be opened from p_init or p_take.
(define (problem room-1)
  (:domain room)
  (:objects r1 r2 - robot
            fb - box
            p_init p_take p_drop p_back p_crate p_r2 b_init b_goal - position
            d1 - door)
  (:init (at r1 p_init) (free r1) (at r2 p_r2) (free r2)
         (box-at fb b_init)
         (reach p_take b_init) (reach p_drop b_goal)
         (door-switch d1 p_init) (door-switch d1 p_take))
  (:goal (box-at fb b_goal)))
