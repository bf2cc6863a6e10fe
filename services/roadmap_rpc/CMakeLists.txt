# placeholder: replaced by the owner of services/roadmap_rpc
