# placeholder: replaced by the owner of tests/distributed
