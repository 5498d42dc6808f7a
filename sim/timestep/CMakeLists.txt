# The time-step rules: the paper's start-up schedule (Eq. 25) and its [timestep] scene section.
target_sources(blast_sim PRIVATE timestep_params.cpp timestep_schedule.cpp)
