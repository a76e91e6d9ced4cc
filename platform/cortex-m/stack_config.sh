# Shared by size_report.sh and run_firmware.sh: how the worst-case stack of
# an image is computed (stack_usage.awk over the images' .ci files).
#
# Indirect calls in lib/ and in the firmware, and what they can reach:
#   Reset_Handler  -> static constructors (_GLOBAL__sub_I_*) of the image
#   trainer_step, tell (trainer.cpp), update_architecture -> the TrainerSink callbacks (on_episode, on_decision,
#                     on_switch_begin, on_switch_end in any object)
#   largest_storage (mcu_profile.cpp) -> mcu_profile_config / mcu_golden_config
#   plant_validate, plant_spec, ... (plant_table.cpp) -> that operation of every plant
#                     entry (<plant>_plant_<op> in lib/src/plant_<plant>.cpp)
#   the callers of agent_ops() (agent_table.h) -> the operations each calls, in
#                     every agent: <name>_agent::<op>[_variant] in lib/src/agent_pool.cpp,
#                     grow_update.cpp and race_update.cpp, grouped by phase: a step
#                     and its update (trainer_step, tell, ...), configuration and
#                     init (trainer_init, carve, ...), deployment (trainer_trained_network,
#                     trainer_candidate*), checkpoints (checkpoint_*, write_payload, ...)
# A new indirect call elsewhere makes the analysis fail until it is listed.
stack_indirect='Reset_Handler=>_GLOBAL__sub_I_;plant_validate=>_plant_validate;plant_spec=>_plant_spec;plant_reset=>_plant_reset;plant_observe=>_plant_observe;plant_step=>_plant_step;plant_check_state=>_plant_check_state;plant_synthetic_observation=>_plant_synthetic;(trainer_step|tell|update_architecture|store_and_learn)=>(on_episode|on_decision|on_switch_begin|on_switch_end|_agent[0-9]+(learn|sync_targets|params_finite|update|interval));trainer_space=>_agent[0-9]+shapes;trainer_config_validate=>_agent[0-9]+validate;(trainer_footprint|carve)=>_agent[0-9]+(shapes|carve);trainer_init=>_agent[0-9]+(shapes|carve|controller|start);(trainer_interval_episodes|interval_complete)=>_agent[0-9]+interval;learning_params_finite=>_agent[0-9]+params_finite;(trainer_trained_network|trainer_candidate|trainer_random_return)=>_agent[0-9]+(deployed|candidate|random_return);(checkpoint_|agent_state_io|write_payload|validate_state|io_state)=>_agent[0-9]+(write_state|read_state|check_state|stored_params|write_params|read_params|capacity_params|carve|shapes|interval|deployed);largest_storage=>(mcu_profile_config|mcu_golden_config)'
stack_roots='Reset_Handler'
stack_handlers='Fault_Handler Default_Handler'
stack_library_allowance=64

# stack_bound <script-dir> <build-dir> <image> <port>: prints the report,
# first line "stack <bytes>".
stack_bound() {
  local dir=$1 build=$2 image=$3 port=$4
  awk -f "$dir/stack_usage.awk" -v roots="$stack_roots" -v handlers="$stack_handlers" \
    -v indirect="$stack_indirect" -v library="$stack_library_allowance" \
    "$build"/CMakeFiles/fw_startup.dir/*.ci "$build"/CMakeFiles/fw_port_"$port".dir/*.ci \
    "$build"/CMakeFiles/"$image".dir/*.ci "$build"/nasdqn/lib/CMakeFiles/nasdqn.dir/src/*.ci
}
