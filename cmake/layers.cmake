# The modules, lowest first. A module may include and link only modules listed before it, and only
# those named in RBSO_LAYER_<module> (its direct dependencies; theirs come with them).
set(RBSO_MODULES core collision planning allocation strategy formats engine reports setup experiments)
set(RBSO_LAYER_core "")
set(RBSO_LAYER_collision core)
set(RBSO_LAYER_planning core)
set(RBSO_LAYER_allocation core planning)
set(RBSO_LAYER_strategy core)
set(RBSO_LAYER_formats core)
set(RBSO_LAYER_engine core formats)
set(RBSO_LAYER_reports engine)
set(RBSO_LAYER_setup engine reports collision planning allocation strategy)
set(RBSO_LAYER_experiments setup)
