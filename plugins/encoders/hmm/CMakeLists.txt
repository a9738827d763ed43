mimic_add_plugin(hmm KIND encoder
  SOURCES hmm_encoder.cpp hmm_config.cpp hmm_model.cpp hmm_fit.cpp hmm_retrieval.cpp
          hmm_state_space.cpp
  LIBRARIES mimic_sdk mimic_math mimic_data)
