# antsmc_ndo's tuned gains with the boundary layer phi x1.1 (the rest as tuned): a base that chatters less
sliding:
  phi: [0.083505, 0.208414]
