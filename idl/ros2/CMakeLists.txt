# placeholder: replaced by the owner of idl/ros2
