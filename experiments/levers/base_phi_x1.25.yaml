# antsmc_ndo's tuned gains with the boundary layer phi x1.25 (the rest as tuned): a base that chatters less
sliding:
  phi: [0.094892, 0.236834]
