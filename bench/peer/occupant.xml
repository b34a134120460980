<mujoco model="egress_gebod_50m_aces2">
  <option timestep="0.0001" gravity="-2.206016257081264 0.0 9.555306195826127"/>
  <worldbody>
    <geom name="plane0" type="plane" size="1 1 0.05" pos="0.0 0.2032 0.0" quat="0.0610303168908082 -0.0 0.9981359127995584 0.0" contype="0" conaffinity="0"/>
    <geom name="plane1" type="plane" size="1 1 0.05" pos="0.0 0.2286 -1.016" quat="0.7071067811865475 -0.0 0.7071067811865475 0.0" contype="0" conaffinity="0"/>
    <geom name="plane2" type="plane" size="1 1 0.05" pos="-0.2971996804443571 0.30479999999999996 0.1581787291128996" quat="0.11320321376790662 -0.0 0.9935718556765876 0.0" contype="0" conaffinity="0"/>
    <geom name="plane3" type="plane" size="1 1 0.05" pos="0.026924 0.1905 -0.9652" quat="0.7071067811865475 -0.0 0.7071067811865475 0.0" contype="0" conaffinity="0"/>
    <geom name="plane4" type="plane" size="1 1 0.05" pos="0.456692 0.2032 0.05605779999999999" quat="0.8348410922382677 0.0 0.5504910087462068 0.0" contype="0" conaffinity="0"/>
    <geom name="plane5" type="plane" size="1 1 0.05" pos="-0.0189397252420829 0.30479999999999996 -1.0470975536251408" quat="0.9904344656649076 0.0 -0.1379839455265321 0.0" contype="0" conaffinity="0"/>
    <geom name="plane6" type="plane" size="1 1 0.05" pos="1.3231563339822612 0.30479999999999996 -0.08554715566646603" quat="0.6225146366376195 0.0 -0.7826081568524138 0.0" contype="0" conaffinity="0"/>
    <geom name="plane7" type="plane" size="1 1 0.05" pos="-0.05841999999999999 0.20573999999999998 0.07365999999999999" quat="0.7071067811865475 0.7071067811865475 0.0 -0.0" contype="0" conaffinity="0"/>
    <geom name="plane8" type="plane" size="1 1 0.05" pos="-0.05841999999999999 -0.20573999999999998 0.07365999999999999" quat="0.7071067811865475 -0.7071067811865475 -0.0 0.0" contype="0" conaffinity="0"/>
    <geom name="plane9" type="plane" size="1 1 0.05" pos="-0.012353795131071571 0.2286 -0.6284870824462977" quat="0.7034353115254254 -0.0 0.7107592859042559 0.0" contype="0" conaffinity="0"/>
    <geom name="plane10" type="plane" size="1 1 0.05" pos="0.9453680294531701 0.2286 0.4205701198946381" quat="0.23351203203921925 0.0 -0.9723539123657161 0.0" contype="0" conaffinity="0"/>
    <geom name="plane11" type="plane" size="1 1 0.05" pos="0.0 -0.2286 -1.016" quat="0.7071067811865475 0.7071067811865475 0.0 -0.0" contype="0" conaffinity="0"/>
    <geom name="plane12" type="plane" size="1 1 0.05" pos="0.0 0.2286 -1.016" quat="0.7071067811865475 -0.7071067811865475 0.0 0.0" contype="0" conaffinity="0"/>
    <geom name="plane13" type="plane" size="1 1 0.05" pos="0.0 0.2286 -1.016" quat="0.7071067811865475 -0.0 0.7071067811865475 0.0" contype="0" conaffinity="0"/>
    <geom name="plane14" type="plane" size="1 1 0.05" pos="-0.05841999999999999 0.21589999999999998 0.07365999999999999" quat="0.7071067811865475 -0.7071067811865475 -0.0 0.0" contype="0" conaffinity="0"/>
    <geom name="plane15" type="plane" size="1 1 0.05" pos="-0.05841999999999999 -0.21589999999999998 0.07365999999999999" quat="0.7071067811865475 0.7071067811865475 0.0 -0.0" contype="0" conaffinity="0"/>
    <site name="belt0_p0" pos="0.07596124 -0.2032 0.0097155" size="0.005"/>
    <site name="belt0_p8" pos="0.07596124 0.2032 0.0097155" size="0.005"/>
    <site name="belt1_p0" pos="-0.10349738 0.06095999999999999 -0.6808215999999999" size="0.005"/>
    <site name="belt2_p0" pos="-0.10349738 -0.06095999999999999 -0.6808215999999999" size="0.005"/>
    <body name="LT" pos="0.12156217099656674 2.1937392496666255e-05 -0.10990872256101798" quat="0.9980787668646961 3.816081013329036e-05 0.06195769338675891 0.00013382000056647088">
      <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="11.2808422419" diaginertia="0.10396863967121288 0.09548347901123885 0.12057740953827252"/>
      <freejoint name="root"/>
      <geom name="LT_e0" type="ellipsoid" size="0.11983719999999999 0.1763268 0.1097788" pos="-0.011988799999999999 0.0 0.022479" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
      <site name="belt0_p1" pos="0.06807200000000001 -0.14223999999999998 0.04953" size="0.005"/>
      <site name="belt0_p2" pos="0.10845799999999998 -0.1016 0.0" size="0.005"/>
      <site name="belt0_p3" pos="0.11303 -0.08128 -0.024637999999999997" size="0.005"/>
      <site name="belt0_p4" pos="0.11480799999999998 0.0 -0.064516" size="0.005"/>
      <site name="belt0_p5" pos="0.11303 0.08128 -0.024637999999999997" size="0.005"/>
      <site name="belt0_p6" pos="0.10845799999999998 0.1016 0.0" size="0.005"/>
      <site name="belt0_p7" pos="0.06807200000000001 0.14223999999999998 0.04953" size="0.005"/>
      <site name="belt1_p17" pos="0.11480799999999998 0.0 -0.064516" size="0.005"/>
      <site name="belt2_p17" pos="0.11480799999999998 0.0 -0.064516" size="0.005"/>
      <body name="CT" pos="0.03563383989758843 1.7462823395778646e-05 -0.09813108867877542" quat="0.9929343790475368 0.00040489405133280036 -0.11866392219061019 -0.00016892788531008303">
        <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="2.313321087" diaginertia="0.016360203243198895 0.00914047266833419 0.024732379074145293"/>
        <joint name="P" type="ball" pos="-0.060706 0.0 0.05715" damping="0.647355385228963"/>
        <geom name="CT_e0" type="ellipsoid" size="0.1114806 0.15473679999999998 0.0848614" pos="-0.0371602 0.0 0.0026669999999999997" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
        <geom name="CT_e1" type="ellipsoid" size="0.09652 0.13055599999999998 0.164846" pos="0.0 0.0 0.0" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
        <site name="belt1_p14" pos="0.10388599999999999 0.030479999999999997 -0.09271" size="0.005"/>
        <site name="belt1_p15" pos="0.117602 0.02032 -0.043434" size="0.005"/>
        <site name="belt1_p16" pos="0.121666 0.01016 0.006096" size="0.005"/>
        <site name="belt2_p14" pos="0.10388599999999999 -0.030479999999999997 -0.09271" size="0.005"/>
        <site name="belt2_p15" pos="0.117602 -0.02032 -0.043434" size="0.005"/>
        <site name="belt2_p16" pos="0.121666 -0.01016 0.006096" size="0.005"/>
        <body name="UT" pos="-0.047747633285852645 -0.00024698713106028047 -0.19878771682919585" quat="0.9995056445386459 -0.0006974004126580899 0.03143166695500394 0.00017458659867110017">
          <inertial pos="0 0 0" quat="0.9921147013144778 0.0 0.12533323356430426 0.0" mass="23.9814286019" diaginertia="0.49245567579977007 0.3628055844905799 0.30764639095929747"/>
          <joint name="W" type="ball" pos="-0.008128 0.0 0.177546" damping="0.647355385228963"/>
          <geom name="UT_e0" type="ellipsoid" size="0.12258039999999999 0.16385539999999998 0.1808988" pos="0.0 0.0 -0.0034544000000000003" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
          <geom name="UT_e1" type="ellipsoid" size="0.127 0.0508 0.18567399999999998" pos="0.0 0.0 0.0" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
          <site name="belt1_p1" pos="-0.09398 0.05841999999999999 -0.06883399999999999" size="0.005"/>
          <site name="belt1_p2" pos="-0.069342 0.06095999999999999 -0.079248" size="0.005"/>
          <site name="belt1_p3" pos="-0.0508 0.0635 -0.09550399999999999" size="0.005"/>
          <site name="belt1_p4" pos="-0.030479999999999997 0.06477 -0.1016" size="0.005"/>
          <site name="belt1_p5" pos="-0.0127 0.06604 -0.10413999999999998" size="0.005"/>
          <site name="belt1_p6" pos="0.0127 0.06604 -0.10413999999999998" size="0.005"/>
          <site name="belt1_p7" pos="0.030479999999999997 0.06477 -0.1016" size="0.005"/>
          <site name="belt1_p8" pos="0.0508 0.0635 -0.09550399999999999" size="0.005"/>
          <site name="belt1_p9" pos="0.069342 0.06095999999999999 -0.079248" size="0.005"/>
          <site name="belt1_p10" pos="0.09398 0.05841999999999999 -0.06883399999999999" size="0.005"/>
          <site name="belt1_p11" pos="0.114046 0.0508 -0.029717999999999998" size="0.005"/>
          <site name="belt1_p12" pos="0.12446 0.04699 -0.007619999999999999" size="0.005"/>
          <site name="belt1_p13" pos="0.11912600000000001 0.04064 0.019812" size="0.005"/>
          <site name="belt2_p1" pos="-0.09398 -0.05841999999999999 -0.06883399999999999" size="0.005"/>
          <site name="belt2_p2" pos="-0.069342 -0.06095999999999999 -0.079248" size="0.005"/>
          <site name="belt2_p3" pos="-0.0508 -0.0635 -0.09550399999999999" size="0.005"/>
          <site name="belt2_p4" pos="-0.030479999999999997 -0.06477 -0.1016" size="0.005"/>
          <site name="belt2_p5" pos="-0.0127 -0.06604 -0.10413999999999998" size="0.005"/>
          <site name="belt2_p6" pos="0.0127 -0.06604 -0.10413999999999998" size="0.005"/>
          <site name="belt2_p7" pos="0.030479999999999997 -0.06477 -0.1016" size="0.005"/>
          <site name="belt2_p8" pos="0.0508 -0.0635 -0.09550399999999999" size="0.005"/>
          <site name="belt2_p9" pos="0.069342 -0.06095999999999999 -0.079248" size="0.005"/>
          <site name="belt2_p10" pos="0.09398 -0.05841999999999999 -0.06883399999999999" size="0.005"/>
          <site name="belt2_p11" pos="0.114046 -0.0508 -0.029717999999999998" size="0.005"/>
          <site name="belt2_p12" pos="0.12446 -0.04699 -0.007619999999999999" size="0.005"/>
          <site name="belt2_p13" pos="0.11912600000000001 -0.04064 0.019812" size="0.005"/>
          <body name="N" pos="0.034742466881445194 1.1490537617855697e-06 -0.19863857389335757" quat="0.9437610295720107 9.767853272251263e-06 -0.3306283697534506 8.941088695477715e-06">
            <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="1.0251187562" diaginertia="0.001739966367025297 0.0020902193370109087 0.0026099495505379454"/>
            <joint name="NP" type="ball" pos="-0.023622 0.0 0.037084" damping="0.647355385228963"/>
            <geom name="N_e0" type="ellipsoid" size="0.061010800000000004 0.061010800000000004 0.11135360000000001" pos="-0.012192 0.0 0.0299466" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
            <body name="H" pos="0.07213590256214499 -2.494912769065982e-06 -0.08996544665940193" quat="0.947459402314089 1.614391572126894e-05 -0.3198760352088257 -5.296305937928342e-05">
              <inertial pos="0 0 0" quat="0.9510565162951535 0.0 0.30901699437494745 0.0" mass="4.2138731172999995" diaginertia="0.020427657088193094 0.02330877022839732 0.015139967089700637"/>
              <joint name="HP" type="ball" pos="-0.021081999999999997 0.0 0.049021999999999996" damping="0.647355385228963"/>
              <geom name="H_e0" type="ellipsoid" size="0.09936479999999999 0.0780034 0.14434819999999998" pos="-0.0564896 0.0 -0.008788399999999998" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
            </body>
          </body>
          <body name="RUA" pos="-0.05487585890464174 0.2035136691535502 0.014062515182195524" quat="0.9685518422620255 -0.15018788652303064 -0.03298179967763329 0.19560963289829672">
            <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="1.9096238777" diaginertia="0.012891568992051062 0.013705059761049904 0.0026664419650517537"/>
            <joint name="RS" type="ball" pos="0.013208 -0.005588 -0.13258799999999998" damping="0.647355385228963"/>
            <geom name="RUA_e0" type="ellipsoid" size="0.0501142 0.0501142 0.1676908" pos="0.0 -0.005588 -0.0149352" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
            <body name="RLA" pos="-0.008844398538931389 -0.018033894616164975 0.30816156366955266" quat="0.9998814948788763 -3.0024527414296287e-07 -0.015394680856587902 -1.330781119190938e-07">
              <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="1.8370490985" diaginertia="0.030133053901665367 0.02998617362392947 0.001739966367025297"/>
              <joint name="RE" type="hinge" pos="-0.012954 0.007619999999999999 -0.179832" axis="-2.568803226660199e-07 0.9999999999997846 6.045167772750215e-07" damping="0.647355385228963"/>
              <geom name="RLA_e0" type="ellipsoid" size="0.0448056 0.0448056 0.21927819999999998" pos="0.0 0.015468599999999999 0.014503399999999998" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
            </body>
          </body>
          <body name="LUA" pos="-0.054914532569077516 -0.20356987119776632 0.014036494855733423" quat="0.9684848796204205 0.1504551807065082 -0.033065127999263526 -0.1957216744655129">
            <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="1.9096238777" diaginertia="0.012891568992051062 0.013705059761049904 0.0026664419650517537"/>
            <joint name="LS" type="ball" pos="0.013208 0.005588 -0.13258799999999998" damping="0.647355385228963"/>
            <geom name="LUA_e0" type="ellipsoid" size="0.0501142 0.0501142 0.1676908" pos="0.0 0.005588 -0.0149352" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
            <body name="LLA" pos="-0.008835102288353325 0.018033892403691996 0.30816118105380846" quat="0.999881891763228 3.065978510380374e-07 -0.015368881672920331 1.366696489035757e-07">
              <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="1.8370490985" diaginertia="0.030133053901665367 0.02998617362392947 0.001739966367025297"/>
              <joint name="LE" type="hinge" pos="-0.012954 -0.007619999999999999 -0.179832" axis="2.6388288194498233e-07 0.999999999999775 -6.173241979545718e-07" damping="0.647355385228963"/>
              <geom name="LLA_e0" type="ellipsoid" size="0.0448056 0.0448056 0.21927819999999998" pos="0.0 -0.015468599999999999 0.014503399999999998" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
            </body>
          </body>
        </body>
      </body>
      <body name="RUL" pos="0.16581179116299016 0.1232645202736662 0.08974166487514804" quat="0.7791097557188573 0.03990800292018985 0.6116196875171577 0.1315929241564279">
        <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="9.5390475411" diaginertia="0.15641619730583253 0.16487876100000104 0.04326189103467443"/>
        <joint name="RH" type="ball" pos="-0.008128 -0.049783999999999995 -0.19177" damping="0.647355385228963"/>
        <geom name="RUL_e0" type="ellipsoid" size="0.0856488 0.0856488 0.2979166" pos="0.0 -0.0083058 0.0126492" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
        <body name="RLL" pos="-0.15047411344845568 0.024383929435199837 0.3497977991361299" quat="0.9078985595746045 6.950917205705842e-08 -0.41918993967207374 2.7747530970123613e-07">
          <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="3.7330652051000004" diaginertia="0.057825635496334224 0.058706917162749624 0.006779089741657001"/>
          <joint name="RK" type="hinge" pos="0.017018000000000002 -0.014731999999999999 -0.175514" axis="4.4556377669716096e-07 0.9999999999998369 -3.5884427104782013e-07" damping="0.647355385228963"/>
          <geom name="RLL_e0" type="ellipsoid" size="0.059156600000000004 0.059156600000000004 0.2605278" pos="0.0236728 -0.029260799999999997 0.023444200000000002" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
          <body name="RF" pos="0.04387931546763893 -0.0037113646431368233 0.3176825789117154" quat="0.8765359947673244 -0.0461963819553847 0.45716612196870116 0.1433515995571334">
            <inertial pos="0 0 0" quat="0.9954310845017311 -0.050479834072424186 0.07494182729879278 -0.030862029759007776" mass="0.9344002822" diaginertia="0.004485497712396382 0.004248229571438387 0.0008134907689988401"/>
            <joint name="RA" type="ball" pos="0.034798 -0.008382 -0.07010399999999999" damping="0.647355385228963"/>
            <geom name="RF_e0" type="ellipsoid" size="0.035306 0.048818799999999996 0.1352042" pos="-0.0004064 -0.0167386 0.0" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
          </body>
        </body>
      </body>
      <body name="LUL" pos="0.16576303173713536 -0.12337740491889222 0.08975985402397549" quat="0.7790719222640135 -0.03976529632873007 0.6116083492311845 -0.1319124266263369">
        <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="9.5390475411" diaginertia="0.15641619730583253 0.16487876100000104 0.04326189103467443"/>
        <joint name="LH" type="ball" pos="-0.008128 0.049783999999999995 -0.19177" damping="0.647355385228963"/>
        <geom name="LUL_e0" type="ellipsoid" size="0.0856488 0.0856488 0.2979166" pos="0.0 0.0083058 0.0126492" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
        <body name="LLL" pos="-0.15047084050735393 -0.024383927410198077 0.34980249180248796" quat="0.9079053596554921 -7.673841149330451e-08 -0.41917521146741143 -2.764943772409767e-07">
          <inertial pos="0 0 0" quat="1.0 0.0 0.0 0.0" mass="3.7330652051000004" diaginertia="0.057825635496334224 0.058706917162749624 0.006779089741657001"/>
          <joint name="LK" type="hinge" pos="0.017018000000000002 0.014731999999999999 -0.175514" axis="-4.3772777428771614e-07 0.9999999999998352 3.7114160825191256e-07" damping="0.647355385228963"/>
          <geom name="LLL_e0" type="ellipsoid" size="0.059156600000000004 0.059156600000000004 0.2605278" pos="0.0236728 0.029260799999999997 0.023444200000000002" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
          <body name="LF" pos="0.04388041493914685 0.003726659135059089 0.3176854806770967" quat="0.8765314448607833 0.046098345419733164 0.4571594204757675 -0.14343232895721725">
            <inertial pos="0 0 0" quat="0.9954310845017311 0.050479834072424186 0.07494182729879278 0.030862029759007776" mass="0.9344002822" diaginertia="0.004485497712396382 0.004248229571438387 0.0008134907689988401"/>
            <joint name="LA" type="ball" pos="0.034798 0.008382 -0.07010399999999999" damping="0.647355385228963"/>
            <geom name="LF_e0" type="ellipsoid" size="0.035306 0.048818799999999996 0.1352042" pos="-0.0004064 0.0167386 0.0" quat="1.0 0.0 0.0 0.0" contype="0" conaffinity="0" mass="0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <pair geom1="plane0" geom2="LT_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane0" geom2="RUL_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane0" geom2="LUL_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane1" geom2="LT_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane1" geom2="CT_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane1" geom2="UT_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane1" geom2="H_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane2" geom2="RF_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane2" geom2="LF_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane3" geom2="N_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane3" geom2="H_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane4" geom2="LLL_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane4" geom2="RLL_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane7" geom2="RUL_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane7" geom2="RLL_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane7" geom2="LT_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane8" geom2="LT_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane8" geom2="LUL_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane8" geom2="LLL_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane10" geom2="RF_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane10" geom2="LF_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane11" geom2="LUA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane11" geom2="LLA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane12" geom2="RUA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane12" geom2="RLA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane13" geom2="RLA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane13" geom2="LLA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane13" geom2="RUA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane13" geom2="LUA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane14" geom2="RLA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="plane15" geom2="LLA_e0" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="LT_e0" geom2="RLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="LT_e0" geom2="LLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="CT_e1" geom2="RUA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="CT_e0" geom2="RLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="CT_e1" geom2="LUA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="CT_e0" geom2="LLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="UT_e0" geom2="RLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="UT_e0" geom2="LLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="UT_e1" geom2="RUA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="UT_e1" geom2="LUA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="N_e0" geom2="LUA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="N_e0" geom2="LLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="H_e0" geom2="LUA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="H_e0" geom2="LLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="H_e0" geom2="RUA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="H_e0" geom2="RLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="RUL_e0" geom2="LUL_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="RUL_e0" geom2="RLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="RLL_e0" geom2="LLL_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="RF_e0" geom2="LF_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="RF_e0" geom2="LLL_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="LUL_e0" geom2="LLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="LF_e0" geom2="RLL_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="RUA_e0" geom2="LUA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
    <pair geom1="RLA_e0" geom2="LLA_e0" friction="0.25 0.25 0.005 0.0001 0.0001"/>
  </contact>
  <tendon>
    <spatial name="lap_belt" stiffness="157206.35336300745" springlength="0 0.7073857894580518" width="0.005">
      <site site="belt0_p0"/>
      <site site="belt0_p1"/>
      <site site="belt0_p2"/>
      <site site="belt0_p3"/>
      <site site="belt0_p4"/>
      <site site="belt0_p5"/>
      <site site="belt0_p6"/>
      <site site="belt0_p7"/>
      <site site="belt0_p8"/>
    </spatial>
    <spatial name="right_shoulder_strap" stiffness="142460.88806704944" springlength="0 0.7806040092153113" width="0.005">
      <site site="belt1_p0"/>
      <site site="belt1_p1"/>
      <site site="belt1_p2"/>
      <site site="belt1_p3"/>
      <site site="belt1_p4"/>
      <site site="belt1_p5"/>
      <site site="belt1_p6"/>
      <site site="belt1_p7"/>
      <site site="belt1_p8"/>
      <site site="belt1_p9"/>
      <site site="belt1_p10"/>
      <site site="belt1_p11"/>
      <site site="belt1_p12"/>
      <site site="belt1_p13"/>
      <site site="belt1_p14"/>
      <site site="belt1_p15"/>
      <site site="belt1_p16"/>
      <site site="belt1_p17"/>
    </spatial>
    <spatial name="left_shoulder_strap" stiffness="142460.88806704944" springlength="0 0.7806040092153113" width="0.005">
      <site site="belt2_p0"/>
      <site site="belt2_p1"/>
      <site site="belt2_p2"/>
      <site site="belt2_p3"/>
      <site site="belt2_p4"/>
      <site site="belt2_p5"/>
      <site site="belt2_p6"/>
      <site site="belt2_p7"/>
      <site site="belt2_p8"/>
      <site site="belt2_p9"/>
      <site site="belt2_p10"/>
      <site site="belt2_p11"/>
      <site site="belt2_p12"/>
      <site site="belt2_p13"/>
      <site site="belt2_p14"/>
      <site site="belt2_p15"/>
      <site site="belt2_p16"/>
      <site site="belt2_p17"/>
    </spatial>
  </tendon>
</mujoco>
