# placeholder: replaced by the owner of tests/ros2_interop
