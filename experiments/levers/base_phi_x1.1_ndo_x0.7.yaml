# antsmc_ndo's tuned gains with the boundary layer phi x1.1 and the disturbance observer's gain x0.7
# (the rest as tuned): a base whose disturbance estimate passes less of the encoders' noise
sliding:
  phi: [0.083505, 0.208414]
ndo:
  gain: 37.2493
