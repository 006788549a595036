/**
 * vessel-hydro core: ship entities and hydrostatics, waves, closed-form / time-domain / frequency-domain
 * motions, catenary moorings and hawsers. Runs the same in Node and in a browser; never imports three or the DOM.
 *
 * The public surface is this explicit list (no `export *`): a name not listed here is internal and may change.
 * The API reference (TypeDoc, docs/api) documents exactly these names; tests/docs/api.test.ts checks that, and
 * docs/API.md names the stable contract among them. Layers as in docs/ARCHITECTURE.md, lowest first.
 */

// --- errors, warnings and the one channel type ---
export type { Channel, ChannelRecord } from './channel.js';
export { type ErrorLocation, VesselHydroError } from './errors.js';
export { type HydroWarning, ignoreWarnings, type WarningHandler } from './warnings.js';

// --- math: complex numbers, matrices, decompositions, rotations, interpolation, spectra kernels, the ODE integrator ---
export {
  cabs,
  cadd,
  carg,
  cdiv,
  cmul,
  complex,
  type Complex,
  conj,
  cscale,
  csub,
  expi,
  fromPolar,
} from './math/complex.js';
export { SingularMatrixError } from './math/lu.js';
export { addBlock, addMatrix, type Matrix, type ReadonlyMatrix, zeroMatrix } from './math/matrix.js';
export { OdeError } from './math/ode.js';
export { rotationMatrixZyx } from './math/rotation.js';
export {
  type CrossSpectra,
  detrend,
  type DetrendKind,
  spectralWindow,
  type WelchOptions,
  type WindowKind,
} from './math/welch.js';

// --- environment: water, waves, spectra, irregular seas ---
export { defaultEnvironment, Environment, type EnvironmentOptions } from './environment/environment.js';
export {
  type FrequencyBinning,
  IrregularSea,
  irregularSea,
  type IrregularSeaOptions,
  type OceanGrid,
  OceanGridEvaluator,
  type SeaComponents,
} from './environment/irregular.js';
export { waveRamp } from './environment/ramp.js';
export { RandomSeedError, SeededRandom } from './environment/random.js';
export {
  bretschneider,
  type BretschneiderParams,
  bretschneiderSpectrum,
  cos2sSpreading,
  type DirectionalSpreading,
  discretiseSpreading,
  jonswap,
  type JonswapParams,
  jonswapSpectrum,
  type JonswapSpectrum,
  type MomentOptions,
  PM_TP_OVER_T1,
  PM_TP_OVER_TZ,
  spectralMoments,
  type SpectralMoments,
  SpectrumError,
  type SpectrumOptions,
  type SpectrumTable,
  type SpreadingDiscretisation,
  type SpreadingForm,
  tabulatedSpectrum,
  type TabulatedSpectrumOptions,
  type WaveSpectrum,
} from './environment/spectra.js';
export {
  dispersionOmega,
  encounterFrequency,
  RegularWave,
  type RegularWaveOptions,
  waveCelerity,
  waveGroupVelocity,
  wavelength,
  waveNumber,
  WaveParameterError,
} from './environment/waves.js';

// --- ship entities and hydrostatics ---
export { BaseObject } from './ship/BaseObject.js';
export { DerivedObject } from './ship/DerivedObject.js';
export {
  DEFAULT_PRISMATIC_LENGTH_RATIO,
  Hull,
  type SectionProperties,
  type WaterplaneBounds,
  type WaterplaneProperties,
} from './ship/Hull.js';
export { type FloatingCondition, type MassProperties, Ship, type ShipOptions } from './ship/Ship.js';
export { type ObjectState, type OverrideTarget, ShipState } from './ship/ShipState.js';
export { type Inertia, Structure, type WeightComponent } from './ship/Structure.js';
export { type BodyFrameOrigin, bodyToSpec, midshipBodyOrigin, specToBody } from './ship/frames.js';
export { type HullSteelInputs, hullSteelWeight } from './ship/hullSteelWeight.js';
export {
  draftAtMass,
  hullHydrostatics,
  type Hydrostatics,
  HydrostaticsError,
  type HydrostaticsErrorCode,
  submergedVolume,
} from './ship/hydrostatics.js';
export { type ScaleFactors, scaleShip, type ScaleShipOptions } from './ship/scale.js';
export {
  type BaseObjectSpec,
  type BulkheadSpec,
  type CalculationParametersSpec,
  type DeckSpec,
  type DerivedObjectSpec,
  type FullnessCGMappingSpec,
  type HalfBreadthsSpec,
  type HullAttributesSpec,
  type HullSpec,
  type JsonValue,
  type NumberOrBlank,
  type ObjectOverrideSpec,
  type ObjectOverridesSpec,
  type ParseShipSpecOptions,
  type ReferenceStateSpec,
  type ShipSpec,
  type ShipStateSpec,
  SpecError,
  type StructureSpec,
  type WeightInformationSpec,
} from './ship/spec.js';
export type { ShipWeight, XYZ } from './ship/weight.js';

// --- hydrodynamic data: databases, transfer grids, RAO tables, DOF names, the coupled frequency-domain solve, drift ---
export {
  type ForceMatrices,
  type HydroBody,
  type HydroBodyInput,
  HydroDatabase,
  type HydroDatabaseData,
  type MeanDriftData,
} from './hydro/database.js';
export {
  databaseData,
  type DatabaseData,
  databaseTransferables,
  mergeByPeriod,
  splitInterleaved,
} from './hydro/databaseParts.js';
export { DOF_NAMES, DOF_UNITS, dofIndex, type DofKey, dofLabel, dofName, type DofName } from './hydro/dofs.js';
export {
  DriftError,
  DriftLoads,
  type DriftLoadsOptions,
  type DriftSpectrumOptions,
  meanDriftCoefficients,
  meanDriftLoad,
  newmanForceSpectrum,
  slowDriftStd,
  type SlowDriftStdOptions,
} from './hydro/drift.js';
export { criticalDampingMatrix, naturalPeriod, solveRaos, type SolveRaosOptions } from './hydro/frequency.js';
export { type AxisLookupOptions, type TransferData, TransferGrid, type TransferGridOptions } from './hydro/grid.js';
export { blockDiagonal, rigidBodyMassMatrix, type RigidBodyProperties } from './hydro/massMatrix.js';
export {
  checkFloatingCondition,
  type FloatingBodyProperties,
  type FloatingCheck,
  type FloatingCheckOptions,
  FLOATING_ANGLE_TOLERANCE_DEG,
  FLOATING_MASS_TOLERANCE,
} from './hydro/floatingCheck.js';
export { RaoTable, raoTableFromWamit4, type RaoTableOptions } from './hydro/raoTable.js';

// --- hydro: panel meshes, their checks and hydrostatics ---
export { MESH_FROM_HULL_MAX_PANELS, meshFromHull, type MeshFromHullOptions } from './hydro/mesh/fromHull.js';
export {
  meshHydrostatics,
  type MeshHydrostatics,
  type MeshHydrostaticsOptions,
  meshVolume,
  restoringMatrix,
  type RestoringOptions,
  weightRestoring,
} from './hydro/mesh/hydrostatics.js';
export { waterplaneLid, type WaterplaneLidOptions } from './hydro/mesh/lid.js';
export { gapLid, type GapLidOptions } from './hydro/mesh/gapLid.js';
export {
  createPanelMesh,
  meshFromCorners,
  type MeshFromCornersOptions,
  type PanelMesh,
} from './hydro/mesh/panelMesh.js';
export { clipAtWaterline, meshSymmetry, moveMesh } from './hydro/mesh/transform.js';
export {
  checkBodiesSeparate,
  flipNormals,
  meshBodiesOverlap,
  MeshError,
  type MeshErrorCode,
  meshSize,
  type ValidateMeshOptions,
  validateLidMesh,
  validatePanelMesh,
} from './hydro/mesh/validate.js';

// --- hydro: the panel-method solver ---
export { type BemBody, type BemOptions, solveBem } from './hydro/bem/solver.js';
export type { FieldPointData } from './hydro/bem/fieldPoints.js';
export type { DampingLid } from './hydro/bem/dampingLid.js';

// --- mooring: catenary lines, systems, hawsers, fenders, couplings, stiffness ---
export type {
  CatenaryInitialGuess,
  CatenaryInput,
  CatenaryPoint,
  CatenaryProfile,
  CatenaryStiffness,
} from './mooring/catenary/input.js';
export { CatenarySolution, solveCatenary } from './mooring/catenary/solution.js';
export { type BodyMooring, CouplingLoads, couplingLoads, type CouplingLoadsOptions } from './mooring/couplings.js';
export { MooringError, type MooringErrorCode } from './mooring/errors.js';
export { HullGap, waterlineOutline } from './mooring/gap.js';
export {
  Fender,
  type FenderOptions,
  Hawser,
  type HawserOptions,
  hawserStiffness,
  type HawserStiffnessOptions,
  type SpringLinkMode,
  type SpringLinkOptions,
} from './mooring/hawser.js';
export { spreadMooring, type SpreadMooringOptions } from './mooring/layouts.js';
export { MooringLine, type MooringLineOptions, type MooringLineSpec } from './mooring/line.js';
export {
  fenderLoadDeflection,
  type LoadDeflectionTable,
  type LoadElongationTable,
  type NormalisedFenderCurve,
  type NormalisedRopeCurve,
  PNEUMATIC_FENDER_CURVE,
  ROPE_CURVES,
  ropeLoadElongation,
} from './mooring/linkTables.js';
export { mooringStiffness, MooringSystem, type MooringSystemOptions } from './mooring/system.js';

// --- readers and writers: ship specs, WAMIT, Nemoh, RAO tables, mesh files, Capytaine datasets ---
export {
  type CapytaineDataset,
  readCapytaineDataset,
  readCapytaineFile,
  type ReadCapytaineOptions,
  writeCapytaineDataset,
  type WriteCapytaineOptions,
} from './io/capytaine.js';
export { type MeshReadOptions, parseGdf, parseNemohMesh, parseStl, writeGdf, type WriteGdfOptions } from './io/mesh.js';
export {
  HAMS_G,
  HAMS_RHO,
  hamsPeriod,
  parseHamsControl,
  parseHamsHydrostatic,
  parseHamsPnl,
  readHamsCase,
  type HamsCase,
  type HamsCaseFiles,
  type HamsCaseOptions,
  type HamsControl,
  type HamsFrequencyType,
  type HamsHydrostatic,
} from './io/hams.js';
export {
  type NemohFiles,
  type NemohOptions,
  parseNemohExcitation,
  parseNemohHydrostatics,
  parseNemohRadiation,
  readNemoh,
} from './io/nemoh.js';
export { readNemohCase, type NemohCase, type NemohCaseFiles, type NemohCaseOptions } from './io/nemohCase.js';
export {
  formatRaoTable,
  parseRaoTable,
  type PlainRaoTableData,
  type RaoTableParseOptions,
  type RaoTableUnits,
} from './io/raoTable.js';
export { parseShipSpec } from './io/shipSpec.js';
export { type ParseErrorDetail, WamitParseError } from './io/text.js';
export {
  parseWamit1,
  parseWamit2,
  parseWamit3,
  parseWamit4,
  parseWamit6p,
  parseWamitDrift,
  parseWamitFrc,
  parseWamitHst,
  parseWamitMmx,
  readWamit,
  type ReadWamitOptions,
  type Wamit1Data,
  type Wamit3Data,
  type Wamit4Data,
  type Wamit6pData,
  type WamitDriftData,
  type WamitFiles,
  type WamitFirstColumn,
  type WamitForceMatrices,
  type WamitHstData,
  type WamitOptions,
} from './io/wamit.js';
export { writeWamit, writeWamit4, writeWamit6p, writeWamitMmx, type MmxMatrices, type WriteWamitOptions, type WrittenWamitFiles } from './io/wamitWrite.js';
export { readBemio, readBemioData, writeBemio, type BemioBodyProperties, type BemioData, type ReadBemioOptions, type WriteBemioOptions } from './io/bemio.js';
export type { BemioBodyInput } from './io/bemio/write.js';
export type { IrfGrid as BemioIrfGrid } from './io/bemio/irf.js';
export { writeOrcaflexVesselType, type OrcaflexVesselTypeOptions } from './io/orcaflex.js';

// --- motion models (one contract): closed form, RAO-driven, Fossen, Cummins with radiation memory; response statistics ---
export { CumminsModel } from './motion/cummins/model.js';
export type { CumminsModelOptions } from './motion/cummins/options.js';
export {
  bargeCoefficients,
  type BargeCoefficients,
  BargeError,
  type BargeHydrostatics,
  type BargeParticulars,
  type ShipCoefficientOptions,
  shipCoefficients,
  type ShipCoefficients,
} from './motion/fossen/bargeCoefficients.js';
export {
  type BemCoefficientOptions,
  bemCoefficients,
  type BemCoefficients,
  combineForces,
  earthFrameForces,
  type RegularWaveForceOptions,
  regularWaveForces,
  regularWaveForcesFromDatabase,
} from './motion/fossen/forces.js';
export {
  type CoriolisTerms,
  FossenModel,
  FossenModelError,
  type FossenModelOptions,
  type FossenState,
} from './motion/fossen/model.js';
export { type FleetVessel, JensenFleet, type JensenFleetOptions } from './motion/jensen/fleet.js';
export {
  type JensenFloatingConditionLike,
  type JensenHull,
  type JensenHullParams,
  JensenInputError,
  type JensenOptions,
  jensenParamsFromFloatingCondition,
  prepareJensenHull,
} from './motion/jensen/hull.js';
export { jensenMotions, type JensenMotions, type JensenWave } from './motion/jensen/motions.js';
export { JensenVessel, type JensenVesselOptions, type JensenVesselPlacement } from './motion/jensen/vessel.js';
export {
  type BodyPlacement,
  ClosedFormModel,
  hasPoseAt,
  type LoadFunction,
  type MotionModel,
  type PoseAtTime,
} from './motion/model.js';
export type { RadiationFitEntry } from './motion/radiation/entry.js';
export { fitRadiationStateSpace } from './motion/radiation/fit.js';
export type { RadiationFitOptions } from './motion/radiation/fitOptions.js';
export { type RadiationKernelOptions, RadiationKernels, radiationKernels } from './motion/radiation/kernels.js';
export type { RadiationFitSection } from './motion/radiation/section.js';
export { type RadiationFitDiagnostics, RadiationStateSpace } from './motion/radiation/stateSpace.js';
export {
  type BodyPoint,
  type CustomChannel,
  dofChannel,
  dofChannels,
  type LinearChannel,
  pointMotionChannel,
  type PointMotionOptions,
  relativeMotionChannel,
  type RelativeMotionOptions,
  type ResponseChannel,
  ResponseError,
} from './motion/rao/channels.js';
export { IrregularResponse, type IrregularResponseOptions } from './motion/rao/irregularResponse.js';
export {
  type CallbackCriterion,
  type LimitedStatistic,
  type OperabilityCell,
  type OperabilityCriterion,
  operabilityFraction,
  operabilityIndex,
  type OperabilityOptions,
  operabilityTable,
  type OperabilityTable,
  type StatisticLimit,
} from './motion/rao/operability.js';
export {
  type RaoWave,
  RegularWaveResponse,
  type RegularWaveResponseOptions,
} from './motion/rao/regularWaveResponse.js';
export {
  logFrequencies,
  momentsOfTable,
  mostProbableMaximum,
  responseSpectra,
  type ResponseSpectrum,
  responseStatistics,
  type ResponseStatistics,
  type SeaResponseOptions,
  seaResponseStatistics,
  type SeaState,
  type SpectralResponseOptions,
  statisticsFromMoments,
  transferMoments,
  type TransferMoments,
  transferSquared,
  type TransferSquaredOptions,
} from './motion/rao/spectralStatistics.js';
export {
  type RaoTableLike,
  transferFromJensen,
  transferFromRaoTable,
  type TransferFunction,
} from './motion/rao/transferFunction.js';
export { StillModel } from './motion/still.js';

// --- simulation: the one clock, the one run loop (Scenario) and its sinks, recorded processes, statistics ---
export { SimulationClock, type SimulationClockOptions } from './simulation/clock.js';
export { ProcessRecorder, type ProcessRecorderOptions } from './simulation/process.js';
export { runTimeDomain, type RunTimeDomainOptions, type TimeDomainRunResult } from './simulation/runTimeDomain.js';
export {
  Scenario,
  type ScenarioBody,
  type ScenarioOptions,
  type ScenarioRecordOptions,
} from './simulation/scenario.js';
export type { Sink, SinkOptions } from './simulation/sink.js';
// --- simulation/study: batch studies (grid, seeds, shards) and the contract of a kind of study ---
export type { CellOutput, Study, StudyAxisInfo, StudyCell, StudyColumn, StudyKind, StudyLoadContext } from './simulation/study/kind.js';
export {
  axisColumns,
  bytesDigest,
  cellCount,
  cellSeed,
  type EnvironmentShard,
  MAX_STUDY_CELLS,
  parseShard,
  parseStudy,
  type ParseStudyOptions,
  type Shard,
  shardCells,
  shardFromEnvironment,
  shardOf,
  studyCell,
  studyCells,
  studyInvalid,
  textDigest,
} from './simulation/study/grid.js';
export { STUDY_KINDS } from './simulation/study/kinds.js';
export {
  type ChannelStatistics,
  type ChannelStatisticsOptions,
  type NamedChannelStatistics,
  recorderStatistics,
  type RecorderStatisticsOptions,
  statisticsToCSV,
} from './simulation/statistics.js';
export {
  type ChannelSummary,
  StreamingStatistics,
  type StreamingStatisticsOptions,
} from './simulation/streamingStatistics.js';
// --- simulation/study: a study's results table (CSV and Parquet writers, the reader of both) ---
export {
  checkStudyTable,
  STUDY_COLUMNS_KEY,
  STUDY_METADATA_KEY,
  type StudyTable,
  type StudyTableMetadata,
  writeStudyCsv,
  writeStudyParquet,
} from './simulation/study/table.js';
export { readStudyTable, studyColumnRoles } from './simulation/study/tableRead.js';
export { bemDatabaseStem, bemStudy, mergeBemCells } from './simulation/study/bem.js';
export { type BemCase, type BemCondition, bemConditionKey, type BemHullBlock, type BemSettings } from './simulation/study/bemCase.js';
export { BEM_PAYLOAD_VERSION, decodeDatabaseData, encodeDatabaseData } from './simulation/study/bemPayload.js';
export {
  loadTimeDomainCase,
  runTimeDomainCell,
  type TimeDomainCase,
  timeDomainScenario,
  timeDomainSea,
  timeDomainStudy,
} from './simulation/study/timeDomain.js';
export {
  DEFAULT_ROLL_DAMPING,
  DEFAULT_TIME_DOMAIN_STATISTICS,
  TIME_DOMAIN_STATISTICS,
  type TimeDomainBodyMass,
  type TimeDomainCriterion,
  type TimeDomainLine,
  type TimeDomainSpec,
  type TimeDomainStatistic,
} from './simulation/study/timeDomainCase.js';

// --- twin: measurements (records, CSV reader, live stream), sea-state estimation, model against measurement ---
export {
  CHANNEL_FORMS,
  type ChannelKind,
  ChannelProblem,
  classifyChannel,
  type HeaderCell,
  type MeasurementChannel,
  unitFactor,
  type UnitQuantity,
  unitsOf,
} from './twin/channels.js';
export {
  type AlarmLimit,
  type AlarmState,
  type ChannelComparison,
  compareChannels,
  type CompareOptions,
  evaluateAlarms,
  spectralStatistics,
} from './twin/compare.js';
export { type CsvCell, type DefaultUnits, type MeasurementCsvOptions, readMeasurementCsv } from './twin/csv.js';
export { TwinError } from './twin/errors.js';
export {
  type DirectionalEstimate,
  type DroppedChannel,
  estimateSeaState,
  type MotionRecord,
  type SeaStateDiagnostics,
  type SeaStateEstimate,
  type SeaStateEstimateOptions,
  type SeaStateUncertainty,
} from './twin/estimate.js';
export {
  DEFAULT_GAP_TOLERANCE,
  findSegments,
  type MeasuredBody,
  type MeasuredSeries,
  MeasurementRecord,
  type MeasurementRecordData,
  type RecordSegment,
  type SeaStateInput,
  type SeaStateInputOptions,
  type SnapshotOptions,
} from './twin/record.js';
export { welchCrossSpectra } from './twin/spectral.js';
export {
  MeasurementStream,
  type MeasurementStreamOptions,
  type ReconnectOptions,
  type StreamCounts,
  type StreamState,
  type WebSocketConstructor,
  type WebSocketLike,
} from './twin/stream.js';
export {
  type MeasurementSynthesisOptions,
  type SynthesizedMeasurements,
  synthesizeMeasurements,
} from './twin/synthesize.js';
export { type JensenTableOptions, raoTableFromJensen } from './twin/transfer.js';
